#include "reliefseg/texture/local_properties.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "detail/parallel.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

const VertexData<double>& LocalProperties::operator[](LocalProperty p) const {
  switch (p) {
    case LocalProperty::Planarity:
      return planarity;
    case LocalProperty::MeanCurvature:
      return mean_curvature;
    case LocalProperty::NormalDifference:
      return normal_difference;
  }
  return planarity;
}

double planarity(const SurfaceMesh& mesh, const VertexData<Vec3>& normals, Vertex v,
                 std::span<const Vertex> neighbours) {
  if (neighbours.empty()) return 0;
  Vec3 mean = Vec3::Zero();
  for (Vertex w : neighbours) mean += mesh.position(w);
  mean /= double(neighbours.size());
  return normals[v].dot(mean - mesh.position(v));
}

double normal_difference(const VertexData<Vec3>& normals, Vertex v,
                         std::span<const Vertex> neighbours) {
  if (neighbours.empty()) return 0;
  double sum = 0;
  for (Vertex w : neighbours) sum += normals[w].dot(normals[v]);
  return 1 - sum / double(neighbours.size());
}

std::optional<Paraboloid> fit_paraboloid(const SurfaceMesh& mesh, const VertexData<Vec3>& normals,
                                         Vertex v, std::span<const Vertex> neighbours) {
  const Vec3& n = normals[v];
  if (n.squaredNorm() == 0) return std::nullopt;
  Paraboloid fit;
  fit.t1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  fit.t2 = n.cross(fit.t1);
  const Vec3& p = mesh.position(v);
  const auto others =
      std::count_if(neighbours.begin(), neighbours.end(), [v](Vertex w) { return w != v; });
  const bool linear = others >= 6;  // over-determined, or the fit interpolates the noise
  const int k = linear ? 5 : 3;
  Eigen::Matrix<double, 5, 5> AtA = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> Atz = Eigen::Matrix<double, 5, 1>::Zero();
  // Coordinates are scaled by the neighbours' mean distance so the normal equations stay well
  // conditioned at any model size; the quadratic coefficients scale back by 1 / scale.
  double scale = 0;
  int used = 0;
  for (Vertex w : neighbours) {
    if (w == v) continue;
    scale += (mesh.position(w) - p).norm();
    ++used;
  }
  if (used < 4 || !(scale > 0)) return std::nullopt;  // 3 points fit any quadric exactly
  scale /= used;
  for (Vertex w : neighbours) {
    if (w == v) continue;
    const Vec3 q = (mesh.position(w) - p) / scale;
    const double x = q.dot(fit.t1), y = q.dot(fit.t2), z = q.dot(n);
    Eigen::Matrix<double, 5, 1> row;
    row << x * x, x * y, y * y, x, y;
    AtA.topLeftCorner(k, k) += row.head(k) * row.head(k).transpose();
    Atz.head(k) += z * row.head(k);
  }
  // A tiny ridge keeps nearly degenerate neighbour layouts (points close to a conic) stable.
  AtA.topLeftCorner(k, k).diagonal().array() += 1e-9 * AtA.topLeftCorner(k, k).trace();
  const Eigen::VectorXd c = AtA.topLeftCorner(k, k).ldlt().solve(Atz.head(k));
  if (!c.allFinite()) return std::nullopt;
  fit.a = c[0] / scale;
  fit.b = c[1] / scale;
  fit.c = c[2] / scale;
  fit.d = linear ? c[3] : 0;
  fit.e = linear ? c[4] : 0;
  return fit;
}

double mean_curvature(const SurfaceMesh& mesh, const VertexData<Vec3>& normals, Vertex v,
                      std::span<const Vertex> neighbours) {
  const std::optional<Paraboloid> f = fit_paraboloid(mesh, normals, v, neighbours);
  if (!f) return 0;
  // Mean curvature of the graph z(x, y) at the origin; the sign makes a sphere positive.
  const double g = 1 + f->d * f->d + f->e * f->e;
  return -((1 + f->e * f->e) * 2 * f->a - 2 * f->d * f->e * f->b + (1 + f->d * f->d) * 2 * f->c) /
         (2 * std::pow(g, 1.5));
}

LocalProperties local_properties(const SurfaceMesh& mesh,
                                 std::array<bool, kLocalPropertyCount> which) {
  LocalProperties props{.normals = vertex_normals(mesh, NormalWeighting::Angle),
                        .planarity = VertexData<double>(mesh, 0.0),
                        .mean_curvature = VertexData<double>(mesh, 0.0),
                        .normal_difference = VertexData<double>(mesh, 0.0)};
  const std::int64_t n = std::int64_t(mesh.n_vertices());
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < n; ++i) {
    errors.run([&] {
      const Vertex v{Index(i)};
      const std::vector<Vertex> ring = mesh.one_ring(v);
      if (which[0]) props.planarity[v] = planarity(mesh, props.normals, v, ring);
      if (which[1]) props.mean_curvature[v] = mean_curvature(mesh, props.normals, v, ring);
      if (which[2]) props.normal_difference[v] = normal_difference(props.normals, v, ring);
    });
  }
  errors.rethrow();
  return props;
}

}  // namespace reliefseg
