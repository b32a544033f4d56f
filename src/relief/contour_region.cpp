#include "reliefseg/relief/contour_region.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/kd_tree.h"
#include "reliefseg/core/topology.h"

namespace reliefseg {

namespace {

/// Every contour's snaxels in one list, with each segment's unit direction across the curve.
struct ContourSegments {
  std::vector<Vec3> points;
  std::vector<std::size_t> contour, index;  // per point: its contour and index in it
  std::vector<std::vector<Vec3>> across;    // per contour and segment i (i to i + 1)
};

ContourSegments segments(const SurfaceMesh& mesh, const VertexData<Vec3>& normals,
                         std::span<const Contour> contours) {
  ContourSegments s;
  for (std::size_t k = 0; k < contours.size(); ++k) {
    const SnakeCurve& c = contours[k].curve;
    const std::vector<SnaxelFrame> frames = snaxel_frames(c, mesh, normals, contours[k].side);
    std::vector<Vec3> across;
    const std::size_t count = c.closed ? c.size() : c.size() - 1;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t j = (i + 1) % c.size();
      const Vec3 direction = (c.position(j) - c.position(i)).normalized();
      Vec3 a = frames[i].inward + frames[j].inward;
      a -= a.dot(direction) * direction;
      across.push_back(a.squaredNorm() > 0 ? Vec3(a.normalized()) : Vec3::Zero());
    }
    s.across.push_back(std::move(across));
    for (std::size_t i = 0; i < c.size(); ++i) {
      s.points.push_back(c.position(i));
      s.contour.push_back(k);
      s.index.push_back(i);
    }
  }
  return s;
}

/// The signed distance of p to its nearest contour segment (among those at its 8 nearest
/// snaxels), positive on the segment's side.
double signed_distance(const ContourSegments& s, const VertexKdTree& tree,
                       std::span<const Contour> contours, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity(), side = 0;
  for (const Neighbour& n : tree.k_nearest(p, 8)) {
    const std::size_t point = n.vertex.idx(), k = s.contour[point], i = s.index[point];
    const SnakeCurve& c = contours[k].curve;
    // The segments at snaxel i: before it (i - 1 to i) and after it (i to i + 1).
    for (const bool after : {false, true}) {
      if (!c.closed && ((!after && i == 0) || (after && i + 1 == c.size()))) continue;
      const std::size_t segment = after ? i : c.previous(i);
      const Vec3& a = c.position(segment);
      const Vec3& b = c.position(c.next(segment));
      const Vec3 ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
      const Vec3 q = a + t * ab;
      const double d = (p - q).norm();
      Vec3 across = s.across[k][segment];
      // At a snaxel, the pseudo-normal of both of its segments.
      if (t == 0 || t == 1) {
        const std::size_t corner = t == 0 ? segment : c.next(segment);
        across = Vec3::Zero();
        if (c.closed || corner > 0) across += s.across[k][c.previous(corner)];
        if (c.closed || corner + 1 < c.size()) across += s.across[k][corner];
      }
      if (d < best - 1e-12) best = d, side = (p - q).dot(across);
    }
  }
  return side > 0 ? best : -best;
}

/// The contours' segments and a tree of their snaxels, checked, for signed_distance.
struct ContourField {
  ContourSegments contour_segments;
  VertexKdTree tree;
  ContourField(const SurfaceMesh& mesh, std::span<const Contour> contours)
      : contour_segments(checked_segments(mesh, contours)), tree(contour_segments.points) {}

  static ContourSegments checked_segments(const SurfaceMesh& mesh,
                                          std::span<const Contour> contours) {
    if (contours.empty()) throw InvalidInput("no contour bounds a relief region");
    for (const Contour& c : contours) {
      if (c.curve.size() < 2) {
        throw InvalidInput("a contour of fewer than 2 snaxels bounds nothing");
      }
    }
    return segments(mesh, vertex_normals(mesh), contours);
  }
};

}  // namespace

VertexData<double> signed_contour_distance(const SurfaceMesh& mesh,
                                           std::span<const Contour> contours) {
  const ContourField field(mesh, contours);
  // Components no contour lies on (a scan's loose fragments) are background.
  const Components components = connected_components(mesh);
  std::vector<char> bounded(components.count, 0);
  for (const Contour& c : contours) {
    for (const ClosestPoint& s : c.curve.snaxels)
      bounded[components.face_component[s.point.face]] = 1;
  }
  VertexData<double> distance(mesh.n_vertices(), 0.0);
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(static)
  for (std::int64_t vi = 0; vi < std::int64_t(mesh.n_vertices()); ++vi) {
    errors.run([&] {
      const Vertex v(static_cast<Index>(vi));
      const double d =
          signed_distance(field.contour_segments, field.tree, contours, mesh.position(v));
      distance[v] = bounded[components.vertex_component[v]] ? d : -std::max(std::abs(d), 1e-12);
    });
  }
  errors.rethrow();
  return distance;
}

std::vector<double> signed_contour_distance(const SurfaceMesh& mesh,
                                            std::span<const Contour> contours,
                                            std::span<const Vertex> at) {
  const ContourField field(mesh, contours);
  std::vector<double> distance(at.size());
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < std::int64_t(at.size()); ++i) {
    errors.run([&] {
      distance[std::size_t(i)] = signed_distance(field.contour_segments, field.tree, contours,
                                                 mesh.position(at[std::size_t(i)]));
    });
  }
  errors.rethrow();
  return distance;
}

std::vector<int> contour_region(const SurfaceMesh& mesh, std::span<const Contour> contours) {
  const VertexData<double> distance = signed_contour_distance(mesh, contours);
  std::vector<int> labels(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) labels[v.idx()] = distance[v] >= 0;
  return labels;
}

double boundary_off_contours(const SurfaceMesh& mesh, const VertexData<double>& distance,
                             double clearance) {
  double length = 0;
  for (Face f : mesh.faces()) {
    std::array<Vec3, 3> p;
    std::array<double, 3> d;
    int k = 0, positive = 0;
    bool far = true;
    for (Vertex v : mesh.face_vertices(f)) {
      p[k] = mesh.position(v), d[k] = distance[v];
      far = far && std::abs(d[k]) > clearance;
      positive += d[k] >= 0;
      ++k;
    }
    if (!far || positive == 0 || positive == 3) continue;
    // The zero set of the linear interpolation: a segment between the two edges it crosses.
    std::array<Vec3, 2> ends;
    int e = 0;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if ((d[i] >= 0) == (d[j] >= 0)) continue;
      ends[std::size_t(e++)] = p[i] + d[i] / (d[i] - d[j]) * (p[j] - p[i]);
    }
    length += (ends[0] - ends[1]).norm();
  }
  return length;
}

std::vector<bool> hole_contours(const SurfaceContext& at, std::span<const SnakeCurve> contours) {
  std::vector<int> depth(contours.size(), 0);
  const auto closed =
      std::count_if(contours.begin(), contours.end(), [](const SnakeCurve& c) { return c.closed; });
  if (closed < 2) return std::vector<bool>(contours.size(), false);
  for (std::size_t k = 0; k < contours.size(); ++k) {
    if (!contours[k].closed || contours[k].size() < 2) continue;
    const std::array outer{Contour{contours[k], SnakeSide::Enclosed}};
    const ContourSegments s = segments(at.mesh, at.normals, outer);
    const VertexKdTree tree(s.points);
    for (std::size_t j = 0; j < contours.size(); ++j) {
      if (j == k || !contours[j].closed || contours[j].snaxels.empty()) continue;
      depth[j] += signed_distance(s, tree, outer, contours[j].position(0)) > 0;
    }
  }
  std::vector<bool> holes(contours.size());
  for (std::size_t k = 0; k < contours.size(); ++k) holes[k] = depth[k] % 2 == 1;
  return holes;
}

std::optional<std::size_t> misnested_contour(const SurfaceContext& at,
                                             std::span<const Contour> contours) {
  std::vector<SnakeCurve> curves;
  for (const Contour& c : contours) curves.push_back(c.curve);
  const std::vector<bool> holes = hole_contours(at, curves);
  for (std::size_t k = 0; k < contours.size(); ++k) {
    if (contours[k].curve.closed && holes[k] != (contours[k].side == SnakeSide::Outside)) return k;
  }
  return std::nullopt;
}

std::vector<std::size_t> collapsed_holes(const SurfaceContext& at,
                                         std::span<const Contour> contours) {
  std::vector<std::size_t> collapsed;
  for (std::size_t k = 0; k < contours.size(); ++k) {
    if (contours[k].side != SnakeSide::Outside) continue;
    const SnakeCurve& c = contours[k].curve;
    Vec3 normal = Vec3::Zero(), area = Vec3::Zero();
    for (std::size_t i = 0; i < c.size(); ++i) {
      normal += interpolate(at.mesh, at.normals, c.snaxels[i].point);
      area += (c.position(i) - c.position(0)).cross(c.position(c.next(i)) - c.position(0));
    }
    if (0.5 * std::abs(area.dot(normal.normalized())) < at.edge * at.edge) collapsed.push_back(k);
  }
  return collapsed;
}

std::vector<Contour> initial_contours(
    const SurfaceContext& at, std::span<const Curve> contours, double segment_length,
    const std::function<SnakeSide(const SnakeCurve&)>& open_side) {
  std::vector<SnakeCurve> snakes;
  for (const Curve& c : contours)
    snakes.push_back(initial_snake(at.mesh, at.surface, c, segment_length));
  const std::vector<bool> holes = hole_contours(at, snakes);
  std::vector<Contour> result;
  for (std::size_t k = 0; k < snakes.size(); ++k) {
    const SnakeSide side = !snakes[k].closed ? open_side(snakes[k])
                           : holes[k]        ? SnakeSide::Outside
                                             : SnakeSide::Enclosed;
    result.push_back({std::move(snakes[k]), side});
  }
  return result;
}

}  // namespace reliefseg
