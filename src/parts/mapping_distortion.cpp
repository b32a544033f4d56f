#include "reliefseg/parts/mapping_distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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
  DiskWalker(const FsMesh& fs, int rings)
      : fs_(fs), rings_(rings), slot_(fs.mesh.n_vertices(), -1) {}

  VertexDistortion distortion(Vertex centre, const Vec3& normal) {
    collect(centre);
    shortest_paths();
    VertexDistortion d;
    double area3 = 0, area6 = 0;
    for (const Face f : faces_) {
      const auto [a, b, c] = fs_.mesh.face_vertices(f);
      const Vec6 &pa = fs_.points[a], &pb = fs_.points[b], &pc = fs_.points[c];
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
      Vec3 t = fs_.points[n.vertex].head<3>() - fs_.points[centre].head<3>();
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
      for (const Vertex u : fs_.mesh.one_ring(n.vertex)) {
        if (slot_[u] >= 0) continue;
        slot_[u] = int(nodes_.size());
        nodes_.push_back({u, n.ring + 1});
      }
    }
    // The disk's faces: those around its inner vertices, each taken once (by its first corner).
    const auto inner = [&](Vertex u) { return slot_[u] >= 0 && nodes_[slot_[u]].ring < rings_; };
    for (std::size_t i = 0; i < nodes_.size() && nodes_[i].ring < rings_; ++i) {
      for (const Face f : fs_.mesh.incident_faces(nodes_[i].vertex)) {
        int owner = int(i);
        for (const Vertex u : fs_.mesh.face_vertices(f)) {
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
      const Vec6& p = fs_.points[n.vertex];
      for (const Halfedge h : fs_.mesh.outgoing_halfedges(n.vertex)) {
        const Vertex u = fs_.mesh.to_vertex(h);
        const int s = slot_[u];
        if (s < 0 || nodes_[s].done) continue;
        const Vec6& q = fs_.points[u];
        const double l6 = n.length6 + (q - p).norm();
        if (l6 < nodes_[s].length6) {
          nodes_[s].length6 = l6;
          nodes_[s].length3 = n.length3 + (q.head<3>() - p.head<3>()).norm();
        }
      }
    }
  }

  const FsMesh& fs_;
  const int rings_;
  VertexData<int> slot_;  // index into nodes_, -1 outside the current disk
  std::vector<Node> nodes_;
  std::vector<Face> faces_;
};

}  // namespace

VertexData<VertexDistortion> mapping_distortion(const FsMesh& fs,
                                                const MappingDistortionOptions& options) {
  if (options.rings < 1) throw InvalidInput("mapping distortion: rings must be at least 1");
  const SurfaceMesh& mesh = fs.mesh;
  const VertexData<Vec3> normals = vertex_normals(mesh);
  VertexData<VertexDistortion> result(mesh.n_vertices());
#pragma omp parallel
  {
    DiskWalker walker(fs, options.rings);
#pragma omp for schedule(static)
    for (Index i = 0; i < Index(mesh.n_vertices()); ++i) {
      const Vertex v(i);
      if (!mesh.is_isolated(v)) result[v] = walker.distortion(v, normals[v]);
    }
  }
  return result;
}

}  // namespace reliefseg
