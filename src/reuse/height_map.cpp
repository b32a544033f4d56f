#include "reliefseg/reuse/height_map.h"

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
#include "reliefseg/reuse/conformal_flattening.h"

namespace reliefseg {

namespace {

using Vec2 = Eigen::Vector2d;

constexpr int kMaxSide = 16384;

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
    vertices.push_back(conformal_flattening(base, piece, out.chart));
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
  std::vector<Face> all;
  all.reserve(base.n_faces());
  for (Face f : base.faces()) all.push_back(f);
  out.distortion = flattening_distortion(base, all, out.chart);
  out.seconds = detail::seconds_since(start);
  return out;
}

double height_at(const HeightMap& map, const Eigen::Vector2d& point) {
  const double x = point.x() - 0.5, y = point.y() - 0.5;
  const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
  const double fx = x - i0, fy = y - j0;
  double sum = 0, weight = 0;
  for (int dj = 0; dj < 2; ++dj) {
    for (int di = 0; di < 2; ++di) {
      const int i = i0 + di, j = j0 + dj;
      if (i < 0 || j < 0 || i >= map.width || j >= map.height) continue;
      const float h = map.values[std::size_t(j) * std::size_t(map.width) + std::size_t(i)];
      if (std::isnan(h)) continue;
      const double w = (di ? fx : 1 - fx) * (dj ? fy : 1 - fy);
      sum += w * h, weight += w;
    }
  }
  return weight > 0 ? sum / weight : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace reliefseg
