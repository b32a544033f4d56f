#include "reliefseg/reuse/conformal_flattening.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

using Vec2 = Eigen::Vector2d;

/// The corners of f in an orthonormal frame of its plane, the first at the origin.
std::array<Vec2, 3> local_corners(const SurfaceMesh& mesh, Face f) {
  const auto [a, b, c] = mesh.face_vertices(f);
  const Vec3 ab = mesh.position(b) - mesh.position(a), ac = mesh.position(c) - mesh.position(a);
  const Vec3 e1 = ab.normalized();
  const Vec3 e2 = (ab.cross(ac)).cross(ab).normalized();
  return {Vec2::Zero(), Vec2(ab.norm(), 0), Vec2(ac.dot(e1), ac.dot(e2))};
}

}  // namespace

std::vector<Vertex> conformal_flattening(const SurfaceMesh& mesh, std::span<const Face> faces,
                                         std::vector<Vec2>& chart) {
  std::vector<Vertex> vertices;
  std::vector<Index> local(mesh.n_vertices(), kInvalidIndex);
  for (Face f : faces) {
    for (Vertex v : mesh.face_vertices(f)) {
      if (local[v.idx()] == kInvalidIndex)
        local[v.idx()] = Index(vertices.size()), vertices.push_back(v);
    }
  }
  // Pins: two vertices far apart (the farthest from the first, then the farthest from it).
  const auto farthest = [&](Vertex from) {
    return *std::max_element(vertices.begin(), vertices.end(), [&](Vertex x, Vertex y) {
      return (mesh.position(x) - mesh.position(from)).squaredNorm() <
             (mesh.position(y) - mesh.position(from)).squaredNorm();
    });
  };
  const Vertex p0 = farthest(vertices.front()), p1 = farthest(p0);
  const double span = (mesh.position(p1) - mesh.position(p0)).norm();
  // Unknowns 2k, 2k + 1: u and v of the k-th free vertex.
  std::vector<Index> free(vertices.size(), kInvalidIndex);
  Index unknowns = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (vertices[i] != p0 && vertices[i] != p1) free[i] = unknowns++;
  }
  const auto pinned = [&](Vertex v) { return v == p0 ? Vec2(0, 0) : Vec2(span, 0); };
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * Eigen::Index(faces.size()));
  double area3 = 0;
  for (std::size_t t = 0; t < faces.size(); ++t) {
    const auto q = local_corners(mesh, faces[t]);
    const double area = 0.5 * std::abs(q[1].x() * q[2].y());
    area3 += area;
    if (!(area > 0)) continue;
    const double weight = std::sqrt(area);
    const auto corners = mesh.face_vertices(faces[t]);
    for (int j = 0; j < 3; ++j) {
      // The gradient of corner j's barycentric coordinate: the opposite edge turned a quarter.
      const Vec2 edge = q[(j + 2) % 3] - q[(j + 1) % 3];
      const Vec2 g = weight * Vec2(-edge.y(), edge.x()) / (2 * area);
      // Cauchy-Riemann rows: u_x - v_y and u_y + v_x.
      const Index k = free[local[corners[j].idx()]];
      if (k != kInvalidIndex) {
        entries.emplace_back(2 * t, 2 * k, g.x());
        entries.emplace_back(2 * t, 2 * k + 1, -g.y());
        entries.emplace_back(2 * t + 1, 2 * k, g.y());
        entries.emplace_back(2 * t + 1, 2 * k + 1, g.x());
      } else {
        const Vec2 uv = pinned(corners[j]);
        rhs[2 * t] -= g.x() * uv.x() - g.y() * uv.y();
        rhs[2 * t + 1] -= g.y() * uv.x() + g.x() * uv.y();
      }
    }
  }
  Eigen::SparseMatrix<double> a(2 * Eigen::Index(faces.size()), 2 * unknowns);
  a.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SparseMatrix<double> normal = Eigen::SparseMatrix<double>(a.transpose() * a);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) {
    throw InvalidInput(
        "conformal flattening: the system could not be factorised (no face has an area)");
  }
  const Eigen::VectorXd x = solver.solve(a.transpose() * rhs);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Index k = free[i];
    chart[vertices[i].idx()] =
        k == kInvalidIndex ? pinned(vertices[i]) : Vec2(x[2 * k], x[2 * k + 1]);
  }
  double area2 = 0;
  for (Face f : faces) {
    const auto [a0, b0, c0] = mesh.face_vertices(f);
    const Vec2 u = chart[b0.idx()] - chart[a0.idx()], w = chart[c0.idx()] - chart[a0.idx()];
    area2 += 0.5 * (u.x() * w.y() - u.y() * w.x());
  }
  const double scale = area2 != 0 ? std::sqrt(area3 / std::abs(area2)) : 1.0;
  // A chart that came out mirrored (the pins' order) is turned over: its triangles keep the
  // 3D orientation.
  for (Vertex v : vertices) {
    chart[v.idx()] *= scale;
    if (area2 < 0) chart[v.idx()].y() = -chart[v.idx()].y();
  }
  return vertices;
}

FlatteningDistortion flattening_distortion(const SurfaceMesh& mesh, std::span<const Face> faces,
                                           const std::vector<Vec2>& chart) {
  std::vector<std::pair<double, double>> ratios;  // chart / 3D area, 3D area
  double weight = 0, conformal = 0, worst = 1;
  for (Face f : faces) {
    const auto q = local_corners(mesh, f);
    const double area = 0.5 * std::abs(q[1].x() * q[2].y());
    if (!(area > 0)) continue;
    const auto [a, b, c] = mesh.face_vertices(f);
    Eigen::Matrix2d from, to;
    from << q[1] - q[0], q[2] - q[0];
    to << chart[b.idx()] - chart[a.idx()], chart[c.idx()] - chart[a.idx()];
    const Eigen::Matrix2d map = to * from.inverse();
    const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix2d>(map).singularValues();
    ratios.emplace_back(std::abs(map.determinant()), area);
    const double ratio = s[1] > 0 ? s[0] / s[1] : std::numeric_limits<double>::infinity();
    conformal += area * ratio, weight += area, worst = std::max(worst, ratio);
  }
  FlatteningDistortion d;
  if (ratios.empty()) return d;
  std::sort(ratios.begin(), ratios.end());
  const auto percentile = [&](double p) {
    double sum = 0;
    for (const auto& [ratio, area] : ratios) {
      if ((sum += area) >= p * weight) return ratio;
    }
    return ratios.back().first;
  };
  d.area_p5 = percentile(0.05);
  d.area_p95 = percentile(0.95);
  d.conformal_mean = conformal / weight;
  d.conformal_max = worst;
  return d;
}

}  // namespace reliefseg
