#include "reliefseg/parts/mapping_distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

double VertexDistortion::along(const Vec3& t) const {
  const double a = d_min.dot(t), b = d_max.dot(t);
  const double norm = std::sqrt(a * a + b * b);
  if (norm == 0) return lambda_max;
  return std::hypot(lambda_min * a, lambda_max * b) / norm;
}

namespace {

/// The n-ring disk of one vertex with the R^6 shortest paths from its centre; reused per thread.
class DiskWalker {
 public:
  DiskWalker(const SurfaceMesh& mesh, const VertexData<Vec6>& points, int rings)
      : mesh_(mesh), points_(points), rings_(rings), slot_(mesh.n_vertices(), -1) {}

  VertexDistortion distortion(Vertex centre, const Vec3& normal) {
    collect(centre);
    shortest_paths();
    VertexDistortion d;
    double area3 = 0, area6 = 0;
    for (const Face f : faces_) {
      const auto [a, b, c] = mesh_.face_vertices(f);
      const Vec6 &pa = points_[a], &pb = points_[b], &pc = points_[c];
      area3 += 0.5 * (pb.head<3>() - pa.head<3>()).cross(pc.head<3>() - pa.head<3>()).norm();
      area6 += triangle_area(pa, pb, pc);
    }
    if (area6 > 0) d.radius_ratio = std::sqrt(area3 / area6);
    double best = 2, worst = -1;
    Vec3 best_direction = Vec3::Zero();
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& n = nodes_[i];
      if (n.ring != rings_ || !(n.length6 > 0)) continue;
      const double ratio = std::min(1.0, n.length3 / n.length6);
      Vec3 t = points_[n.vertex].head<3>() - points_[centre].head<3>();
      t -= normal.dot(t) * normal;
      if (ratio < best && t.norm() > 0) {
        best = ratio;
        best_direction = t.normalized();
      }
      worst = std::max(worst, ratio);
    }
    if (worst < 0 || best_direction.isZero()) return d;
    d.lambda_min = best;
    d.lambda_max = std::max(worst, best);
    d.d_min = best_direction;
    d.d_max = normal.cross(best_direction).normalized();
    return d;
  }

 private:
  struct Node {
    Vertex vertex;
    int ring = 0;
    double length6 = 0, length3 = 0;  // along the R^6 shortest path from the centre
    bool done = false;
  };

  void collect(Vertex centre) {
    for (const Node& n : nodes_) slot_[n.vertex] = -1;
    nodes_.clear();
    faces_.clear();
    nodes_.push_back({centre, 0});
    slot_[centre] = 0;
    for (std::size_t head = 0; head < nodes_.size(); ++head) {
      const Node n = nodes_[head];
      if (n.ring == rings_) continue;
      for (const Vertex u : mesh_.one_ring(n.vertex)) {
        if (slot_[u] >= 0) continue;
        slot_[u] = int(nodes_.size());
        nodes_.push_back({u, n.ring + 1});
      }
    }
    // The disk's faces: those around its inner vertices, each taken once (by its first corner).
    const auto inner = [&](Vertex u) { return slot_[u] >= 0 && nodes_[slot_[u]].ring < rings_; };
    for (std::size_t i = 0; i < nodes_.size() && nodes_[i].ring < rings_; ++i) {
      for (const Face f : mesh_.incident_faces(nodes_[i].vertex)) {
        int owner = int(i);
        for (const Vertex u : mesh_.face_vertices(f)) {
          if (inner(u)) owner = std::min(owner, slot_[u]);
        }
        if (owner == int(i)) faces_.push_back(f);
      }
    }
  }

  /// Dijkstra in R^6 over the disk's edges (a few dozen vertices: a linear scan is fastest).
  void shortest_paths() {
    for (Node& n : nodes_) {
      n.length6 = n.length3 = std::numeric_limits<double>::infinity();
      n.done = false;
    }
    nodes_[0].length6 = nodes_[0].length3 = 0;
    for (;;) {
      int next = -1;
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        if (!nodes_[i].done && (next < 0 || nodes_[i].length6 < nodes_[next].length6))
          next = int(i);
      }
      if (next < 0 || std::isinf(nodes_[next].length6)) break;
      Node& n = nodes_[next];
      n.done = true;
      const Vec6& p = points_[n.vertex];
      for (const Halfedge h : mesh_.outgoing_halfedges(n.vertex)) {
        const Vertex u = mesh_.to_vertex(h);
        const int s = slot_[u];
        if (s < 0 || nodes_[s].done) continue;
        const Vec6& q = points_[u];
        const double l6 = n.length6 + (q - p).norm();
        if (l6 < nodes_[s].length6) {
          nodes_[s].length6 = l6;
          nodes_[s].length3 = n.length3 + (q.head<3>() - p.head<3>()).norm();
        }
      }
    }
  }

  const SurfaceMesh& mesh_;
  const VertexData<Vec6>& points_;
  const int rings_;
  VertexData<int> slot_;  // index into nodes_, -1 outside the current disk
  std::vector<Node> nodes_;
  std::vector<Face> faces_;
};

}  // namespace

VertexData<VertexDistortion> mapping_distortion(const SurfaceMesh& mesh,
                                                const VertexData<Vec6>& points,
                                                const MappingDistortionOptions& options) {
  if (options.rings < 1) throw InvalidInput("mapping distortion: rings must be at least 1");
  if (points.size() != mesh.n_vertices()) {
    throw InvalidInput("mapping distortion: one R^6 point per vertex is needed");
  }
  const VertexData<Vec3> normals = vertex_normals(mesh);
  VertexData<VertexDistortion> result(mesh.n_vertices());
  detail::ParallelErrors errors;
#pragma omp parallel
  {
    std::optional<DiskWalker> walker;
    errors.run([&] { walker.emplace(mesh, points, options.rings); });
#pragma omp for schedule(static)
    for (Index i = 0; i < Index(mesh.n_vertices()); ++i) {
      errors.run([&] {
        const Vertex v(i);
        if (!mesh.is_isolated(v)) result[v] = walker->distortion(v, normals[v]);
      });
    }
  }
  errors.rethrow();
  return result;
}

}  // namespace reliefseg
