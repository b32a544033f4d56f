#include "reliefseg/relief/height_map.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "detail/timing.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/topology.h"

namespace reliefseg {

namespace {

using Vec2 = Eigen::Vector2d;

constexpr int kMaxSide = 16384;

/// The corners of f in an orthonormal frame of its plane, the first at the origin.
std::array<Vec2, 3> local_corners(const SurfaceMesh& mesh, Face f) {
  const auto [a, b, c] = mesh.face_vertices(f);
  const Vec3 ab = mesh.position(b) - mesh.position(a), ac = mesh.position(c) - mesh.position(a);
  const Vec3 e1 = ab.normalized();
  const Vec3 e2 = (ab.cross(ac)).cross(ab).normalized();
  return {Vec2::Zero(), Vec2(ab.norm(), 0), Vec2(ac.dot(e1), ac.dot(e2))};
}

/// LSCM of the faces `faces` (one connected piece) into `chart`, scaled to the piece's area;
/// returns the piece's vertices.
std::vector<Vertex> flatten(const SurfaceMesh& mesh, const std::vector<Face>& faces,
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
    throw InvalidInput("height map: the flattening's system could not be factorised");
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

/// The plane the map is seen in: x and y axes perpendicular to the faces' mean normal, x the
/// model's x (or y) axis projected on it, so that a relief on a plane z = c maps as seen from
/// above.
std::pair<Vec3, Vec3> view_axes(const SurfaceMesh& mesh) {
  Vec3 normal = Vec3::Zero();
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    normal += (mesh.position(b) - mesh.position(a)).cross(mesh.position(c) - mesh.position(a));
  }
  normal = normal.squaredNorm() > 0 ? Vec3(normal.normalized()) : Vec3::UnitZ();
  Vec3 x = Vec3::UnitX() - normal.x() * normal;
  if (x.norm() < 0.1) x = Vec3::UnitY() - normal.y() * normal;
  x.normalize();
  return {x, normal.cross(x)};
}

/// Turns and moves the piece's chart onto its vertices' view coordinates (the rotation of least
/// squares, Kabsch), so that the map keeps the scan's orientation and layout.
void align(const SurfaceMesh& mesh, const std::vector<Vertex>& vertices,
           const std::pair<Vec3, Vec3>& axes, std::vector<Vec2>& chart) {
  Vec2 chart_mean = Vec2::Zero(), view_mean = Vec2::Zero();
  const auto view = [&](Vertex v) {
    return Vec2(mesh.position(v).dot(axes.first), mesh.position(v).dot(axes.second));
  };
  for (Vertex v : vertices) chart_mean += chart[v.idx()], view_mean += view(v);
  chart_mean /= double(vertices.size());
  view_mean /= double(vertices.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (Vertex v : vertices) {
    covariance += (view(v) - view_mean) * (chart[v.idx()] - chart_mean).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d turn = svd.matrixU() * svd.matrixV().transpose();
  if (turn.determinant() < 0) {  // a rotation, never a mirror: the chart keeps its orientation
    Eigen::Matrix2d flip = Eigen::Matrix2d::Identity();
    flip(1, 1) = -1;
    turn = svd.matrixU() * flip * svd.matrixV().transpose();
  }
  for (Vertex v : vertices) chart[v.idx()] = turn * (chart[v.idx()] - chart_mean) + view_mean;
}

FlatteningDistortion distortion(const SurfaceMesh& mesh, const std::vector<Vec2>& chart) {
  std::vector<std::pair<double, double>> ratios;  // chart / 3D area, 3D area
  double weight = 0, conformal = 0, worst = 1;
  for (Face f : mesh.faces()) {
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

}  // namespace

HeightMap make_height_map(const SurfaceMesh& base, std::span<const double> heights,
                          const HeightMapOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (heights.size() != base.n_vertices() ||
      !std::all_of(heights.begin(), heights.end(), [](double h) { return std::isfinite(h); })) {
    throw InvalidInput(fmt::format("height map: {} heights for {} vertices, or one not finite",
                                   heights.size(), base.n_vertices()));
  }
  if (base.n_faces() == 0) throw InvalidInput("height map: the base has no face");
  HeightMap out;
  out.pixel = options.pixel > 0 ? options.pixel : mean_edge_length(base);
  if (!(out.pixel > 0) || !std::isfinite(out.pixel)) {
    throw InvalidInput(fmt::format("height map: pixel {} must be positive", options.pixel));
  }
  const Components pieces = connected_components(base);
  std::vector<std::vector<Face>> faces(pieces.count);
  for (Face f : base.faces()) faces[pieces.face_component[f]].push_back(f);
  out.chart.assign(base.n_vertices(), Vec2::Zero());
  const auto axes = view_axes(base);
  std::vector<std::vector<Vertex>> vertices;
  std::vector<Eigen::AlignedBox2d> boxes;
  for (const std::vector<Face>& piece : faces) {
    if (piece.empty()) continue;
    vertices.push_back(flatten(base, piece, out.chart));
    align(base, vertices.back(), axes, out.chart);
    Eigen::AlignedBox2d box;
    for (Vertex v : vertices.back()) box.extend(out.chart[v.idx()]);
    boxes.push_back(box);
  }
  out.charts = vertices.size();
  // Charts that overlap where the scan's layout puts them (a base that turns round) go side by
  // side along x instead, in the order of their places, four pixels apart.
  bool overlap = false;
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    for (std::size_t b = a + 1; b < boxes.size(); ++b)
      overlap = overlap || boxes[a].intersects(boxes[b]);
  }
  if (overlap) {
    std::vector<std::size_t> order(boxes.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return boxes[a].min().x() < boxes[b].min().x();
    });
    double x = boxes[order.front()].min().x();
    for (const std::size_t k : order) {
      const Vec2 shift(x - boxes[k].min().x(), 0);
      for (Vertex v : vertices[k]) out.chart[v.idx()] += shift;
      x += boxes[k].sizes().x() + 4 * out.pixel;
    }
  }
  Eigen::AlignedBox2d box;
  for (Face f : base.faces()) {
    for (Vertex v : base.face_vertices(f)) box.extend(out.chart[v.idx()]);
  }
  const double w = std::ceil(box.sizes().x() / out.pixel),
               h = std::ceil(box.sizes().y() / out.pixel);
  if (!(w + 1 <= kMaxSide && h + 1 <= kMaxSide)) {
    throw InvalidInput(fmt::format(
        "height map: pixels of {:.3g} make an image of {:.0f} x {:.0f}, over {} a side; give a "
        "larger pixel",
        out.pixel, w + 1, h + 1, kMaxSide));
  }
  out.width = int(w) + 1;
  out.height = int(h) + 1;
  out.values.assign(std::size_t(out.width) * std::size_t(out.height),
                    std::numeric_limits<float>::quiet_NaN());
  // Pixel (i, j)'s centre: x = min.x + (i + 0.5) pixel, y = max.y - (j + 0.5) pixel.
  for (Face f : base.faces()) {
    const auto [a, b, c] = base.face_vertices(f);
    const Vec2 &pa = out.chart[a.idx()], &pb = out.chart[b.idx()], &pc = out.chart[c.idx()];
    const double det = (pb - pa).x() * (pc - pa).y() - (pb - pa).y() * (pc - pa).x();
    if (det == 0) continue;
    Eigen::AlignedBox2d t;
    t.extend(pa).extend(pb).extend(pc);
    const int i0 = std::max(0, int(std::floor((t.min().x() - box.min().x()) / out.pixel - 0.5)));
    const int i1 =
        std::min(out.width - 1, int(std::ceil((t.max().x() - box.min().x()) / out.pixel)));
    const int j0 = std::max(0, int(std::floor((box.max().y() - t.max().y()) / out.pixel - 0.5)));
    const int j1 =
        std::min(out.height - 1, int(std::ceil((box.max().y() - t.min().y()) / out.pixel)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Vec2 p(box.min().x() + (i + 0.5) * out.pixel, box.max().y() - (j + 0.5) * out.pixel);
        const double l1 = ((p - pa).x() * (pc - pa).y() - (p - pa).y() * (pc - pa).x()) / det;
        const double l2 = ((pb - pa).x() * (p - pa).y() - (pb - pa).y() * (p - pa).x()) / det;
        const double l0 = 1 - l1 - l2;
        if (l0 < -1e-12 || l1 < -1e-12 || l2 < -1e-12) continue;
        out.values[std::size_t(j) * std::size_t(out.width) + std::size_t(i)] =
            float(l0 * heights[a.idx()] + l1 * heights[b.idx()] + l2 * heights[c.idx()]);
      }
    }
  }
  out.distortion = distortion(base, out.chart);
  out.seconds = detail::seconds_since(start);
  return out;
}

}  // namespace reliefseg
