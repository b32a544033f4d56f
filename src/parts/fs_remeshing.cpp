#include "reliefseg/parts/fs_remeshing.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "detail/parallel.h"
#include "detail/timing.h"
#include "input_surface.h"
#include "reliefseg/core/editable_mesh.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/mesh_builder.h"

namespace reliefseg {

namespace {

using detail::InputSurface;

constexpr int kMaxPasses = 100;
/// FsNormals::Auto averages normals over patches where the input has at least this many times
/// the triangles asked: an edge asked for then spans at least 4 input edges, and normals at the
/// input's resolution vary more by a fine scan's noise than by shape. Remeshed to 4,000 faces
/// with one-ring normals, the 4M-vertex bird scene (noise 0.02 mm at 0.06 mm edges) ended at 634
/// faces; with 2-ring quadric normals the 10M one still ended at 503.
constexpr std::size_t kPatchNormalsFaceRatio = 16;
/// Patch normals average over this fraction of the R^3 edge asked for (the 2-ring fit's width
/// at the ratio above).
constexpr double kPatchRadiusPerEdge = 0.5;

/// A split must leave halves at most this fraction of the edge's R^6 length (0.5 on a plane).
constexpr double kSplitShrink = 0.8;

/// The edge of `faces` equilateral triangles of total area `area`.
double equilateral_edge(double area, std::size_t faces) {
  return std::sqrt(4 * area / (std::sqrt(3.0) * double(faces)));
}

Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b - a).cross(c - a);
}

class Remesher {
 public:
  Remesher(const InputSurface& surface, const FsRemeshingOptions& options)
      : surface_(surface), options_(options), mesh_(surface.mesh()) {
    const SurfaceMesh& input = surface.mesh();
    for (Vertex v : input.vertices()) {
      point_.push_back(surface.embedding().points[v]);
      on_input_.push_back(surface_point(input, v));
    }
    double area = 0;
    for (Face f : input.faces()) {
      const auto [a, b, c] = input.face_vertices(f);
      const auto& p = surface.embedding().points;
      area += triangle_area(p[a], p[b], p[c]);
    }
    if (!(area > 0)) throw InvalidInput("remeshing: the mesh has zero area");
    set_target_length(equilateral_edge(area, options.target_faces));
  }

  double target_length() const { return target_; }

  void run() {
    for (int round = 0; round < options_.iterations; ++round) {
      split_long_edges();
      collapse_short_edges();
      collect_garbage();
      equalize_valences();
      relax();
      if (round + 2 < options_.iterations) {
        const double ratio = double(mesh_.n_live_faces()) / double(options_.target_faces);
        if (std::abs(ratio - 1) > 0.01) set_target_length(target_ * std::sqrt(ratio));
      }
      if (options_.progress) options_.progress(round + 1, options_.iterations);
    }
  }

  FsMesh result() const {
    const EditableMesh::Compacted c = mesh_.compact();
    std::vector<Vec3> points(c.n_vertices);
    FsMesh out;
    out.on_input = VertexData<SurfacePoint>(c.n_vertices);
    out.points = VertexData<Vec6>(c.n_vertices);
    for (std::size_t v = 0; v < c.new_vertex.size(); ++v) {
      const Index n = c.new_vertex[v];
      if (n == kInvalidIndex) continue;
      points[n] = mesh_.position(Vertex(Index(v)));
      out.on_input[Vertex(n)] = on_input_[v];
      out.points[Vertex(n)] = point_[v];
    }
    out.mesh = make_mesh(std::move(points), c.triangles, "the remeshing");
    return out;
  }

 private:
  /// Drops the deleted elements, so later passes scan only live ones.
  void collect_garbage() {
    FsMesh live = result();
    mesh_ = EditableMesh(live.mesh);
    on_input_ = std::move(live.on_input.raw());
    point_ = std::move(live.points.raw());
  }

  void set_target_length(double length) {
    target_ = length;
    low_ = 0.8 * length;
    high_ = 4.0 / 3.0 * length;
  }
  double length(Vertex a, Vertex b) const { return (point_[a.idx()] - point_[b.idx()]).norm(); }
  void place(Vertex v, const SurfacePoint& p) {
    on_input_[v.idx()] = p;
    mesh_.position(v) = surface_.position(p);
    point_[v.idx()] = surface_.point(p);
  }

  void split_long_edges() {
    std::vector<char> refused(mesh_.n_edges(), 0);
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      bool changed = false;
      const std::size_t n = mesh_.n_edges();
      refused.resize(n, 0);
      for (Index i = 0; i < n; ++i) {
        const Edge e(i);
        if (mesh_.is_deleted(e) || refused[i]) continue;
        const Halfedge h = mesh_.halfedge(e, 0);
        const Vertex a = mesh_.from_vertex(h), b = mesh_.to_vertex(h);
        if (length(a, b) <= high_) continue;
        const Vec3 middle = 0.5 * (mesh_.position(a) + mesh_.position(b));
        const SurfacePoint p = mesh_.is_boundary(e)
                                   ? surface_.project_to_boundary(middle)
                                   : surface_.project(middle, on_input_[a.idx()].face);
        // The midpoint may project onto another sheet (a thin wall): then the halves are no
        // shorter in R^6 and the edge is left as it is.
        const Vec6 x = surface_.point(p);
        const double limit = kSplitShrink * length(a, b);
        if ((x - point_[a.idx()]).norm() > limit || (x - point_[b.idx()]).norm() > limit) {
          refused[i] = 1;
          continue;
        }
        const Vertex v = mesh_.add_vertex();
        point_.emplace_back();
        on_input_.emplace_back();
        place(v, p);
        mesh_.split(e, v);
        changed = true;
      }
      if (!changed) break;
    }
  }

  /// Whether removing from_vertex(h) into to_vertex(h) keeps the mesh manifold, makes no edge
  /// long and turns no face over.
  bool collapse_ok(Halfedge h) const {
    if (!mesh_.is_collapse_ok(h)) return false;
    const Vertex v0 = mesh_.from_vertex(h), v1 = mesh_.to_vertex(h);
    const Vec3& p1 = mesh_.position(v1);
    for (Halfedge o : mesh_.outgoing_halfedges(v0)) {
      const Vertex a = mesh_.to_vertex(o);
      // No edge may become long, or longer if it was already (noisy normals leave some so).
      if (a != v1 && length(v1, a) > std::max(high_, length(v0, a))) return false;
      if (mesh_.is_boundary(o)) continue;
      const Vertex b = mesh_.to_vertex(mesh_.next(o));
      if (a == v1 || b == v1) continue;
      const Vec3& pa = mesh_.position(a);
      const Vec3& pb = mesh_.position(b);
      const Vec3 before = triangle_normal(mesh_.position(v0), pa, pb);
      const Vec3 after = triangle_normal(p1, pa, pb);
      // A degenerate face may become anything but a turned one; no face may become degenerate.
      if (before.dot(after) < 0 || (after.isZero() && !before.isZero())) return false;
    }
    return true;
  }

  void collapse_short_edges() {
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      bool changed = false;
      const std::size_t n = mesh_.n_edges();
      for (Index i = 0; i < n; ++i) {
        const Edge e(i);
        if (mesh_.is_deleted(e)) continue;
        const Halfedge h01 = mesh_.halfedge(e, 0), h10 = mesh_.halfedge(e, 1);
        const Vertex v0 = mesh_.from_vertex(h01), v1 = mesh_.to_vertex(h01);
        if (length(v0, v1) >= low_) continue;
        const bool b0 = mesh_.is_boundary(v0), b1 = mesh_.is_boundary(v1);
        // A boundary vertex is kept where the other end is interior.
        const bool remove0 = !(b0 && !b1) && collapse_ok(h01);
        const bool remove1 = !(b1 && !b0) && collapse_ok(h10);
        if (remove0 && remove1) {
          mesh_.collapse(mesh_.valence(v1) < mesh_.valence(v0) ? h10 : h01);
        } else if (remove0) {
          mesh_.collapse(h01);
        } else if (remove1) {
          mesh_.collapse(h10);
        } else {
          continue;
        }
        changed = true;
      }
      if (!changed) break;
    }
  }

  /// (valence + change - target)^2 with valence_[v] for v's valence (kept by
  /// equalize_valences), the target 4 on the boundary and 6 inside.
  int valence_deviation(Vertex v, int change) const {
    const int target = mesh_.is_boundary(v) ? 4 : 6;
    const int d = valence_[v.idx()] + change - target;
    return d * d;
  }

  bool flip_improves(Edge e) const {
    const Halfedge h0 = mesh_.halfedge(e, 0), h1 = mesh_.halfedge(e, 1);
    const Vertex u = mesh_.from_vertex(h0), v = mesh_.to_vertex(h0);
    const Vertex c = mesh_.to_vertex(mesh_.next(h0)), d = mesh_.to_vertex(mesh_.next(h1));
    const int before = valence_deviation(u, 0) + valence_deviation(v, 0) + valence_deviation(c, 0) +
                       valence_deviation(d, 0);
    const int after = valence_deviation(u, -1) + valence_deviation(v, -1) +
                      valence_deviation(c, 1) + valence_deviation(d, 1);
    if (after >= before || !mesh_.is_flip_ok(e)) return false;
    // The new diagonal must not be long in R^6: across a sharp feature it would be, so flips
    // keep features. Nor may the two new triangles fold onto each other in R^3.
    if (length(c, d) > high_) return false;
    const Vec3 &pu = mesh_.position(u), &pv = mesh_.position(v);
    const Vec3 &pc = mesh_.position(c), &pd = mesh_.position(d);
    return triangle_normal(pu, pd, pc).dot(triangle_normal(pd, pv, pc)) > 0;
  }

  void equalize_valences() {
    // Valences kept in step with the flips rather than counted round each vertex at every
    // test (a flip takes one from the edge's ends and gives one to the opposite corners).
    valence_.assign(mesh_.n_vertices(), 0);
    for (Index i = 0; i < mesh_.n_vertices(); ++i) {
      const Vertex v(i);
      if (!mesh_.is_deleted(v) && mesh_.halfedge(v).is_valid()) valence_[i] = int(mesh_.valence(v));
    }
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      bool changed = false;
      for (Index i = 0; i < mesh_.n_edges(); ++i) {
        const Edge e(i);
        if (mesh_.is_deleted(e) || mesh_.is_boundary(e) || !flip_improves(e)) continue;
        const Halfedge h0 = mesh_.halfedge(e, 0), h1 = mesh_.halfedge(e, 1);
        --valence_[mesh_.from_vertex(h0).idx()];
        --valence_[mesh_.to_vertex(h0).idx()];
        ++valence_[mesh_.to_vertex(mesh_.next(h0)).idx()];
        ++valence_[mesh_.to_vertex(mesh_.next(h1)).idx()];
        mesh_.flip(e);
        changed = true;
      }
      if (!changed) break;
    }
  }

  /// The point of the input face under v whose R^6 image is nearest the R^6 centroid of v's
  /// neighbours, projected back onto the input; v itself where the face is degenerate.
  SurfacePoint relaxed(Vertex v) const {
    Vec6 centroid = Vec6::Zero();
    int n = 0;
    for (Halfedge h : mesh_.outgoing_halfedges(v)) {
      centroid += point_[mesh_.to_vertex(h).idx()];
      ++n;
    }
    centroid /= double(n);
    const SurfacePoint& p = on_input_[v.idx()];
    const auto target = surface_.nearest_in_face_plane(p, centroid);
    if (!target) return p;
    const SurfacePoint q = surface_.project(target->position, p.face);
    // A move that jumps onto another sheet (a thin wall, the normal turned round) or farther
    // than an edge in R^6 is refused.
    if ((surface_.point(q) - point_[v.idx()]).norm() > target_) return p;
    return q;
  }

  void relax() {
    std::vector<Index> movable;
    for (Index i = 0; i < mesh_.n_vertices(); ++i) {
      const Vertex v(i);
      if (!mesh_.is_deleted(v) && mesh_.halfedge(v).is_valid() && !mesh_.is_boundary(v)) {
        movable.push_back(i);
      }
    }
    std::vector<SurfacePoint> moved(movable.size());
    detail::ParallelErrors errors;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < movable.size(); ++k) {
      errors.run([&] { moved[k] = relaxed(Vertex(movable[k])); });
    }
    errors.rethrow();
    for (std::size_t k = 0; k < movable.size(); ++k) place(Vertex(movable[k]), moved[k]);
  }

  const InputSurface& surface_;
  const FsRemeshingOptions& options_;
  EditableMesh mesh_;
  std::vector<Vec6> point_;
  std::vector<SurfacePoint> on_input_;
  std::vector<int> valence_;  ///< per vertex, during equalize_valences
  double target_ = 0, low_ = 0, high_ = 0;
};

/// The checks fs_remesh documents, before any work.
void check_remeshing_input(const SurfaceMesh& input, const FsRemeshingOptions& options) {
  if (options.target_faces < kMinTargetFaces) {
    throw InvalidInput(fmt::format("remeshing: target of {} faces is under {}",
                                   options.target_faces, kMinTargetFaces));
  }
  if (options.target_faces > max_remeshed_faces(input.n_faces())) {
    throw InvalidInput(fmt::format(
        "remeshing: target of {} faces is more than {} for an input of {} faces (64 times the "
        "input, at least 1M): finer triangles than the input's add no detail",
        options.target_faces, max_remeshed_faces(input.n_faces()), input.n_faces()));
  }
  if (options.iterations < 1) {
    throw InvalidInput(fmt::format("remeshing: {} iterations (at least 1)", options.iterations));
  }
  // A triangle soup (each face with its own corners) has no edges to split, collapse or flip
  // between faces: it came back as its own face count, and partitioned into one-face parts.
  std::size_t alone = 0;
  for (Face f : input.faces()) {
    const auto neighbours = input.face_neighbours(f);
    alone +=
        std::none_of(neighbours.begin(), neighbours.end(), [](Face g) { return g.is_valid(); });
  }
  if (input.n_faces() > 1 && 2 * alone > input.n_faces()) {  // one triangle is no soup
    throw InvalidInput(fmt::format(
        "remeshing: {} of the {} faces share no edge with another: a triangle soup, whose faces "
        "the remeshing cannot join; weld its coincident vertices first",
        alone, input.n_faces()));
  }
}

FsRemeshing remesh(const ClosestPointQuery& query, const FsRemeshingOptions& options) {
  const SurfaceMesh& input = query.mesh();
  const auto start = std::chrono::steady_clock::now();
  FsRemeshing out;
  FsEmbeddingOptions embedding = options.embedding;
  if (embedding.normals == FsNormals::Auto) {  // w = 0 (uniform) gives the normals no weight
    embedding.normals = embedding.sensitivity > 0 &&
                                input.n_faces() >= kPatchNormalsFaceRatio * options.target_faces
                            ? FsNormals::Patch
                            : FsNormals::OneRing;
  }
  if (embedding.normals == FsNormals::Patch && embedding.patch_radius == 0) {
    embedding.patch_radius =
        kPatchRadiusPerEdge * equilateral_edge(surface_area(input), options.target_faces);
  }
  out.embedding = fs_embedding(input, embedding);
  const InputSurface surface(query, out.embedding);
  Remesher remesher(surface, options);
  remesher.run();
  out.mesh = remesher.result();
  out.target_length = remesher.target_length();
  out.seconds = detail::seconds_since(start);
  return out;
}

}  // namespace

FsRemeshing fs_remesh(const SurfaceMesh& input, const FsRemeshingOptions& options) {
  check_remeshing_input(input, options);
  return remesh(ClosestPointQuery(input), options);
}

FsRemeshing fs_remesh(const ClosestPointQuery& input, const FsRemeshingOptions& options) {
  check_remeshing_input(input.mesh(), options);
  return remesh(input, options);
}

}  // namespace reliefseg
