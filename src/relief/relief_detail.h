#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "detail/parallel.h"
#include "detail/statistics.h"
#include "detail/timing.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/snake/energy_terms.h"
#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg::detail {

struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit

  double offset(const Vec3& p) const { return (p - point).dot(normal); }
};

/// Some vertices' centroid and principal axes: the columns of `axes` by increasing spread, the
/// first normal to the least-squares plane.
struct PrincipalAxes {
  Vec3 centre = Vec3::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

inline PrincipalAxes principal_axes(const SurfaceMesh& mesh, std::span<const Vertex> vertices) {
  PrincipalAxes p;
  for (Vertex v : vertices) p.centre += mesh.position(v);
  p.centre /= double(vertices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (Vertex v : vertices) {
    const Vec3 d = mesh.position(v) - p.centre;
    covariance += d * d.transpose();
  }
  p.axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors();
  return p;
}

/// The least-squares plane of some vertices (through their centroid, normal to their least
/// spread), its normal on the side their vertex `normals` face on the whole.
inline Plane fit_plane(const SurfaceMesh& mesh, std::span<const Vertex> vertices,
                       const VertexData<Vec3>& normals) {
  const PrincipalAxes p = principal_axes(mesh, vertices);
  Vec3 facing = Vec3::Zero();
  for (Vertex v : vertices) facing += normals[v];
  const Vec3 normal = p.axes.col(0);
  return {p.centre, normal.dot(facing) < 0 ? Vec3(-normal) : normal};
}

/// A least-squares quadric height field z = c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2 over
/// some vertices, in the frame of their principal axes (z along the least spread, either way
/// round): a patch of a textured surface with its base's slope and curvature, whose heights
/// over it are the texture's (over a plane they keep the curvature, of the order of R^2 / rho
/// over a patch of radius R on a base of radius rho).
class Quadric {
 public:
  Quadric(const SurfaceMesh& mesh, std::span<const Vertex> vertices)
      : frame_(principal_axes(mesh, vertices)) {
    const auto n = Eigen::Index(vertices.size());
    Eigen::MatrixXd a(n, 6);
    Eigen::VectorXd w(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vec3 l = local(mesh.position(vertices[std::size_t(i)]));
      a.row(i) << 1, l.y(), l.z(), l.y() * l.y(), l.y() * l.z(), l.z() * l.z();
      w(i) = l.x();
    }
    c_ = a.colPivHouseholderQr().solve(w);
  }

  /// A point's in-plane coordinates.
  Eigen::Vector2d xy(const Vec3& p) const {
    const Vec3 l = local(p);
    return {l.y(), l.z()};
  }
  /// A point's height over the quadric, along the frame's normal.
  double height(const Vec3& p) const {
    const Vec3 l = local(p);
    const double x = l.y(), y = l.z();
    return l.x() - (c_[0] + c_[1] * x + c_[2] * y + c_[3] * x * x + c_[4] * x * y + c_[5] * y * y);
  }

 private:
  Vec3 local(const Vec3& p) const { return frame_.axes.transpose() * (p - frame_.centre); }

  PrincipalAxes frame_;
  Eigen::Matrix<double, 6, 1> c_;
};

/// The geodesic balls of radius kBackgroundBall h round some vertices on a relief's contours,
/// the vertices' signed distance from the contours (relief/contour_region.h) and, per ball, the
/// background: its vertices beyond h / 2 on the background's side. Used round the snaxels of
/// contours near the foot (relief/relief_foot.h, relief/relief_wall.h).
class ContourBalls {
 public:
  static constexpr double kBackgroundBall = 1.5;     ///< radius, in h
  static constexpr std::size_t kMinBackground = 10;  ///< vertices that make a background plane

  ContourBalls(const SurfaceMesh& mesh, std::span<const Contour> contours,
               std::span<const Vertex> centres, double h)
      : balls_(centres.size()), slot_(mesh.n_vertices(), kInvalidIndex), h_(h) {
    ParallelErrors errors;
#pragma omp parallel
    {
      std::optional<BoundedDijkstra> dijkstra;
      errors.run([&] { dijkstra.emplace(mesh); });
#pragma omp for schedule(dynamic, 16)
      for (std::size_t i = 0; i < centres.size(); ++i) {
        errors.run([&] {
          for (const Reached& r : dijkstra->run(std::array{centres[i]}, kBackgroundBall * h)) {
            balls_[i].push_back(r.vertex);
          }
        });
      }
    }
    errors.rethrow();
    std::vector<Vertex> held;
    for (const std::vector<Vertex>& ball : balls_) {
      for (Vertex v : ball) {
        if (slot_[v.idx()] == kInvalidIndex) slot_[v.idx()] = Index(held.size()), held.push_back(v);
      }
    }
    distance_ = signed_contour_distance(mesh, contours, held);
  }

  std::size_t size() const {
    return balls_.size();
  }
  std::span<const Vertex> ball(std::size_t i) const {
    return balls_[i];
  }
  /// The signed contour distance of a vertex in a ball (+ on the relief's side).
  double distance(Vertex v) const {
    return distance_[slot_[v.idx()]];
  }
  /// Ball i's background, or nothing if it has fewer than kMinBackground vertices.
  std::vector<Vertex> background(std::size_t i) const {
    std::vector<Vertex> background;
    for (Vertex v : balls_[i]) {
      if (distance(v) < -0.5 * h_) background.push_back(v);
    }
    if (background.size() < kMinBackground) background.clear();
    return background;
  }

 private:
  std::vector<std::vector<Vertex>> balls_;
  std::vector<Index> slot_;
  std::vector<double> distance_;
  double h_;
};

/// The plane through the centroid of some vertices, normal to their mean vertex normal: on a
/// narrow strip of background (between a relief's legs, in a concave corner) the least-squares
/// plane may tilt about the strip's axis.
inline Plane mean_normal_plane(const SurfaceMesh& mesh, std::span<const Vertex> vertices,
                               const VertexData<Vec3>& normals) {
  Vec3 centroid = Vec3::Zero(), normal = Vec3::Zero();
  for (Vertex v : vertices) centroid += mesh.position(v), normal += normals[v];
  return {centroid / double(vertices.size()), normal.normalized()};
}

/// The side of an open snake on which `score(i, frame, q)` sums larger, over the surface points
/// q at each of `distances` across every snaxel i, both ways (Left when they tie).
template <class Score>
SnakeSide side_scoring_more(const SnakeCurve& snake, const SurfaceMesh& mesh,
                            const ClosestPointQuery& surface, const VertexData<Vec3>& normals,
                            std::span<const double> distances, Score score) {
  const std::vector<SnaxelFrame> frames = snaxel_frames(snake, mesh, normals, SnakeSide::Left);
  double left = 0;
  for (std::size_t i = 0; i < snake.size(); ++i) {
    for (double d : distances) {
      for (double side : {1.0, -1.0}) {
        const ClosestPoint q = surface.closest(snake.position(i) + side * d * frames[i].inward);
        left += side * score(i, frames[i], q);
      }
    }
  }
  return left >= 0 ? SnakeSide::Left : SnakeSide::Right;
}

/// Evolves each of a relief's contours in turn by `evolve(k, contour, others)`, those moving
/// outwards (in the relief's holes) first, each given the others' curves as they stand, to keep
/// clear of (EvolutionOptions::obstacles): the contours never cross, and a contour moving in
/// meets the holes' contours on the relief rather than inside the holes.
template <class Evolve>
void evolve_apart(std::vector<Contour>& contours, Evolve evolve) {
  std::vector<std::size_t> order(contours.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_partition(order.begin(), order.end(),
                        [&](std::size_t k) { return contours[k].side == SnakeSide::Outside; });
  for (std::size_t k : order) {
    std::vector<SnakeCurve> others;
    for (std::size_t j = 0; j < contours.size(); ++j) {
      if (j != k) others.push_back(contours[j].curve);
    }
    evolve(k, contours[k], std::span<const SnakeCurve>(others));
  }
}

/// A snake phase's energy: tension, bending and deflation by `weights` (the deflation balanced
/// against the other two, snake/energy_terms.h, or not) and a per-vertex feature field.
class PhaseEnergy {
 public:
  enum class Deflation { Fixed, Balanced };

  PhaseEnergy(const SnakeWeights& weights, Deflation deflation, double feature_weight,
              const SurfaceMesh& mesh, const VertexData<double>& field)
      : tension_(weights.tension),
        bending_(weights.bending),
        deflation_(deflation == Deflation::Balanced
                       ? DeflationEnergy(weights.deflation, {&tension_, &bending_})
                       : DeflationEnergy(weights.deflation)),
        feature_(feature_weight, mesh, field) {}
  PhaseEnergy(const PhaseEnergy&) = delete;
  PhaseEnergy& operator=(const PhaseEnergy&) = delete;

  std::vector<EnergyTerm*> terms() { return {&tension_, &bending_, &deflation_, &feature_}; }

 private:
  TensionEnergy tension_;
  BendingEnergy bending_;
  DeflationEnergy deflation_;
  FieldEnergy feature_;
};

/// Evolves a contour on `at` into its side at `segment_length`, for at most `max_iterations`,
/// clear of the other contours `others` (snake/snake_evolution.h).
inline EvolutionReport evolve_contour(Contour& contour, const SurfaceContext& at,
                                      std::span<EnergyTerm* const> terms, double segment_length,
                                      int max_iterations, std::span<const SnakeCurve> others) {
  return evolve_snake(contour.curve, at.mesh, at.surface, at.normals, terms,
                      {.segment_length = segment_length,
                       .side = contour.side,
                       .max_iterations = max_iterations,
                       .obstacles = others});
}

/// Adds evolution `later` of a contour to the report of its earlier ones: the iterations and
/// seconds summed, the convergence and moves of the last.
inline void add_evolution(EvolutionReport& total, const EvolutionReport& later) {
  total = {.iterations = total.iterations + later.iterations,
           .converged = later.converged,
           .moves = later.moves,
           .seconds = total.seconds + later.seconds};
}

/// A normalised field (relief/contour_optimisation.h, relief/smoothed_boundary.h): `values`
/// divided by the 99th percentile of their magnitudes (or by 1 when that is 0).
inline void normalise_by_p99(std::span<double> values) {
  std::vector<double> magnitudes(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) magnitudes[i] = std::abs(values[i]);
  const double p99 = magnitudes.empty() ? 0 : quantile(magnitudes, 0.99);
  const double scale = p99 > 0 ? p99 : 1.0;
  for (double& v : values) v /= scale;
}

/// The step energy of a normalised planarity P: -sign(P) P^2 (paper 000 eq. 15).
inline double step_energy(double p) {
  return -(p > 0 ? 1 : -1) * p * p;
}

}  // namespace reliefseg::detail
