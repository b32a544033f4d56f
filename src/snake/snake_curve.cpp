#include "reliefseg/snake/snake_curve.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

namespace {

/// Shortest edge paths between vertices, searched within 1.5 times their straight distance
/// first (enough on a surface that does not fold between them), then without bound.
class EdgePaths {
 public:
  explicit EdgePaths(const SurfaceMesh& mesh)
      : mesh_(mesh), dijkstra_(mesh), distance_(mesh.n_vertices(), -1) {}

  /// The vertices of a shortest path from `from` to `to`, both included; empty if the two are
  /// not connected.
  std::vector<Vertex> operator()(Vertex from, Vertex to) {
    const double straight = (mesh_.position(from) - mesh_.position(to)).norm();
    for (double bound : {1.5 * straight + 1e-9, std::numeric_limits<double>::infinity()}) {
      // Dijkstra from `to`, then down the distances from `from`.
      const std::vector<Reached>& reached = dijkstra_.run(std::array{to}, bound);
      for (const Reached& r : reached) distance_[r.vertex.idx()] = r.distance;
      std::vector<Vertex> path = descend(from, to);
      for (const Reached& r : reached) distance_[r.vertex.idx()] = -1;
      if (!path.empty()) return path;
    }
    return {};
  }

 private:
  std::vector<Vertex> descend(Vertex from, Vertex to) const {
    if (distance_[from.idx()] < 0) return {};
    std::vector<Vertex> path{from};
    for (Vertex v = from; v != to;) {
      // The predecessor: the neighbour through which v's distance was reached.
      Vertex best = v;
      double best_gap = std::numeric_limits<double>::infinity();
      for (Halfedge h : mesh_.outgoing_halfedges(v)) {
        const Vertex w = mesh_.to_vertex(h);
        const double d = distance_[w.idx()];
        if (d < 0 || d >= distance_[v.idx()]) continue;
        const double gap =
            std::abs(d + (mesh_.position(w) - mesh_.position(v)).norm() - distance_[v.idx()]);
        if (gap < best_gap) best_gap = gap, best = w;
      }
      if (best == v) break;
      path.push_back(v = best);
    }
    return path;
  }

  const SurfaceMesh& mesh_;
  BoundedDijkstra dijkstra_;
  std::vector<double> distance_;  // -1 outside the last search
};

}  // namespace

double curve_length(const SnakeCurve& curve) {
  double length = 0;
  const std::size_t segments = curve.closed ? curve.size() : curve.size() - 1;
  for (std::size_t i = 0; i < segments && curve.size() > 1; ++i) {
    length += (curve.position((i + 1) % curve.size()) - curve.position(i)).norm();
  }
  return length;
}

SnakeCurve initial_snake(const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                         const Curve& curve, double segment_length) {
  if (!(segment_length > 0)) {
    throw InvalidInput(fmt::format("snake segment length {} is not positive", segment_length));
  }
  check_curves(surface, {curve});
  std::vector<ClosestPoint> snapped;
  for (const Vec3& p : curve.points) snapped.push_back(surface.closest(p));
  if (!curve.closed) {
    // An open curve's ends go on to the border, along which they slide (check_curves has made
    // sure it is near).
    const MeshBorder border(mesh);
    snapped.front() = surface.closest(border.nearest(snapped.front().position));
    snapped.back() = surface.closest(border.nearest(snapped.back().position));
  }
  EdgePaths edge_path(mesh);
  SnakeCurve joined{.closed = curve.closed};
  const std::size_t legs = curve.closed ? snapped.size() : snapped.size() - 1;
  for (std::size_t k = 0; k < legs; ++k) {
    const ClosestPoint& a = snapped[k];
    const ClosestPoint& b = snapped[(k + 1) % snapped.size()];
    const std::vector<Vertex> path =
        edge_path(nearest_vertex(mesh, a.point), nearest_vertex(mesh, b.point));
    if (path.empty()) {
      throw InvalidInput(
          fmt::format("contour points {} and {} lie on parts of the mesh that are not connected", k,
                      (k + 1) % snapped.size()));
    }
    joined.snaxels.push_back(a);
    // The path's inner vertices (its ends are the corners next to a and b).
    for (std::size_t j = 1; j + 1 < path.size(); ++j) {
      joined.snaxels.push_back(surface.closest(mesh.position(path[j])));
    }
  }
  if (!curve.closed) joined.snaxels.push_back(snapped.back());
  return resample(surface, joined, segment_length);
}

SnakeCurve resample(const ClosestPointQuery& surface, const SnakeCurve& curve,
                    double segment_length) {
  const double total = curve_length(curve);
  const std::size_t segments =
      std::max<std::size_t>(std::size_t(std::lround(total / segment_length)), curve.closed ? 3 : 1);
  const double spacing = total / double(segments);
  SnakeCurve result{.closed = curve.closed};
  const std::size_t points = curve.closed ? segments : segments + 1;
  std::size_t segment = 0;
  double start = 0;  // arc length at the start of `segment`
  for (std::size_t k = 0; k < points; ++k) {
    const double s = std::min(double(k) * spacing, total);
    for (;;) {
      const Vec3& a = curve.position(segment);
      const Vec3& b = curve.position((segment + 1) % curve.size());
      const double length = (b - a).norm();
      const bool last = segment + 1 >= (curve.closed ? curve.size() : curve.size() - 1);
      if (s <= start + length || last) {
        const double t = length > 0 ? std::clamp((s - start) / length, 0.0, 1.0) : 0.0;
        // The tree search, pruned from the start by the segment's first snaxel's face.
        result.snaxels.push_back(
            surface.closest(a + t * (b - a), curve.snaxels[segment].point.face));
        break;
      }
      start += length;
      ++segment;
    }
  }
  return result;
}

Curve to_curve(const SnakeCurve& snake) {
  Curve curve{.closed = snake.closed};
  for (const ClosestPoint& s : snake.snaxels) curve.points.push_back(s.position);
  return curve;
}

}  // namespace reliefseg
