#include "reliefseg/parts/fs_hierarchy.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "detail/parallel.h"
#include "detail/timing.h"
#include "input_surface.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/mesh_builder.h"

namespace reliefseg {

namespace {

using detail::InputSurface;

/// Armijo's sufficient-decrease constant and the most step halvings tried.
constexpr double kArmijo = 1e-4;
constexpr int kMaxHalvings = 8;

/// The coarse mesh with every triangle split into 4 at its edges' midpoints, projected onto
/// the input; the vertex on coarse edge e is n_vertices + e.
FsMesh subdivide(const InputSurface& surface, const FsMesh& coarse) {
  const SurfaceMesh& c = coarse.mesh;
  const std::size_t nv = c.n_vertices(), n = nv + c.n_edges();
  std::vector<Vec3> positions(c.positions().raw());
  positions.resize(n);
  FsMesh fine;
  fine.on_input = VertexData<SurfacePoint>(n);
  fine.points = VertexData<Vec6>(n);
  for (Vertex v : c.vertices()) {
    fine.on_input[v] = coarse.on_input[v];
    fine.points[v] = coarse.points[v];
  }
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < c.n_edges(); ++i) {
    errors.run([&] {
      const Edge e(i);
      const Halfedge h = c.halfedge(e, 0);
      const Vertex a = c.from_vertex(h);
      const Vec3 middle = 0.5 * (c.position(a) + c.position(c.to_vertex(h)));
      const SurfacePoint p = c.is_boundary(e) ? surface.project_to_boundary(middle)
                                              : surface.project(middle, coarse.on_input[a].face);
      const Vertex v(Index(nv + i));
      fine.on_input[v] = p;
      fine.points[v] = surface.point(p);
      positions[v.idx()] = surface.position(p);
    });
  }
  errors.rethrow();
  std::vector<std::array<Index, 3>> triangles;
  triangles.reserve(4 * c.n_faces());
  for (Face f : c.faces()) {
    const Halfedge h0 = c.halfedge(f), h1 = c.next(h0), h2 = c.next(h1);
    const Index a = c.from_vertex(h0).idx(), b = c.from_vertex(h1).idx(),
                d = c.from_vertex(h2).idx();
    const Index ab = Index(nv) + c.edge(h0).idx(), bd = Index(nv) + c.edge(h1).idx(),
                da = Index(nv) + c.edge(h2).idx();
    triangles.push_back({a, ab, da});
    triangles.push_back({ab, b, bd});
    triangles.push_back({da, bd, d});
    triangles.push_back({ab, bd, da});
  }
  fine.mesh = make_mesh(std::move(positions), triangles, "the hierarchy's subdivision");
  return fine;
}

/// Spring-energy relaxation of the vertices from `first` on, the others fixed.
class SpringRelaxation {
 public:
  SpringRelaxation(const InputSurface& surface, FsMesh& mesh) : surface_(surface), mesh_(mesh) {}

  void sweep(Index first) {
    const SurfaceMesh& m = mesh_.mesh;
    std::vector<SurfacePoint> moved(m.n_vertices() - first);
    detail::ParallelErrors errors;
#pragma omp parallel for schedule(static)
    for (Index i = first; i < m.n_vertices(); ++i) {
      errors.run([&] { moved[i - first] = step(Vertex(i)); });
    }
    errors.rethrow();
    for (Index i = first; i < m.n_vertices(); ++i) {
      const Vertex v(i);
      mesh_.on_input[v] = moved[i - first];
      mesh_.points[v] = surface_.point(moved[i - first]);
      mesh_.mesh.position(v) = surface_.position(moved[i - first]);
    }
  }

 private:
  static double energy(const std::vector<Vec6>& neighbours, const Vec6& x) {
    double e = 0;
    for (const Vec6& y : neighbours) e += (x - y).squaredNorm();
    return e;
  }

  /// One descent step of v's spring energy: the Newton step towards the R^6 centroid of its
  /// neighbours in the linear map of its input face, halved until Armijo's condition holds.
  SurfacePoint step(Vertex v) const {
    const SurfacePoint& p = mesh_.on_input[v];
    if (mesh_.mesh.is_boundary(v)) return p;  // stays on the input's boundary
    std::vector<Vec6> neighbours;
    Vec6 centroid = Vec6::Zero();
    for (Vertex w : mesh_.mesh.one_ring(v)) {
      neighbours.push_back(mesh_.points[w]);
      centroid += mesh_.points[w];
    }
    centroid /= double(neighbours.size());
    const auto target = surface_.nearest_in_face_plane(p, centroid);
    if (!target) return p;
    // The energy n |x - centroid|^2 + const falls along the step at the rate slope.
    const Vec6& x = mesh_.points[v];
    const double slope = -2 * double(neighbours.size()) * (target->point - x).squaredNorm();
    if (!(slope < 0)) return p;
    const double e0 = energy(neighbours, x);
    const Vec3& here = mesh_.mesh.position(v);
    const Vec3 direction = target->position - here;
    double t = 1;
    for (int k = 0; k < kMaxHalvings; ++k, t *= 0.5) {
      const SurfacePoint q = surface_.project(here + t * direction, p.face);
      if (energy(neighbours, surface_.point(q)) <= e0 + kArmijo * t * slope) return q;
    }
    return p;
  }

  const InputSurface& surface_;
  FsMesh& mesh_;
};

}  // namespace

void check_hierarchy_faces(std::size_t input_faces, std::size_t coarsest_faces, int levels) {
  const double finest = double(coarsest_faces) * std::pow(4.0, levels);
  if (finest > double(max_remeshed_faces(input_faces))) {
    const std::string asked = levels == 0 ? fmt::format("a level of {} faces", coarsest_faces)
                                          : fmt::format("{} levels above {} faces ({:.0f} faces)",
                                                        levels, coarsest_faces, finest);
    throw InvalidInput(fmt::format(
        "remeshing: {} is more than {} for an input of {} faces (64 times the input, at least "
        "1M): finer triangles than the input's add no detail",
        asked, max_remeshed_faces(input_faces), input_faces));
  }
}

namespace {

/// The checks fs_hierarchy documents, before any work.
void check_hierarchy_input(const SurfaceMesh& input, const FsRemeshing& coarsest,
                           const FsHierarchyOptions& options) {
  if (options.levels < 0) {
    throw InvalidInput(fmt::format("hierarchy: {} levels (at least 0)", options.levels));
  }
  if (options.relaxation_sweeps < 0) {
    throw InvalidInput(
        fmt::format("hierarchy: {} relaxation sweeps (at least 0)", options.relaxation_sweeps));
  }
  check_hierarchy_faces(input.n_faces(), coarsest.mesh.mesh.n_faces(), options.levels);
}

/// The levels above `coarsest`, on the input `query` searches (inputs checked).
FsHierarchy build_levels(const ClosestPointQuery& query, const FsRemeshing& coarsest,
                         const FsHierarchyOptions& options) {
  const SurfaceMesh& input = query.mesh();
  const InputSurface surface(query, coarsest.embedding);
  FsHierarchy out;
  out.levels.push_back({.mesh = coarsest.mesh, .seconds = coarsest.seconds});
  for (int l = 1; l <= options.levels; ++l) {
    const auto start = std::chrono::steady_clock::now();
    const FsMesh& coarse = out.levels.back().mesh;
    FsLevel level{.mesh = subdivide(surface, coarse)};
    SpringRelaxation relaxation(surface, level.mesh);
    for (int s = 0; s < options.relaxation_sweeps; ++s) {
      relaxation.sweep(Index(coarse.mesh.n_vertices()));
    }
    level.parent.resize(level.mesh.mesh.n_faces());
    for (Index f = 0; f < level.parent.size(); ++f) level.parent[f] = f / 4;
    level.seconds = detail::seconds_since(start);
    out.levels.push_back(std::move(level));
    if (options.progress) options.progress(l, options.levels);
  }
  for (FsLevel& level : out.levels) {
    level.input_face = closest_faces(level.mesh.mesh, surface.query());
  }
  std::vector<Index> face = closest_faces(input, out.levels.back().mesh.mesh);
  for (std::size_t l = out.levels.size(); l-- > 0;) {
    if (l + 1 < out.levels.size()) {
      for (Index& f : face) f = out.levels[l + 1].parent[f];
    }
    out.levels[l].face_of_input = face;
  }
  return out;
}

}  // namespace

FsHierarchy fs_hierarchy(const SurfaceMesh& input, const FsRemeshing& coarsest,
                         const FsHierarchyOptions& options) {
  check_hierarchy_input(input, coarsest, options);
  return build_levels(ClosestPointQuery(input), coarsest, options);
}

FsHierarchy fs_hierarchy(const ClosestPointQuery& query, const FsRemeshing& coarsest,
                         const FsHierarchyOptions& options) {
  check_hierarchy_input(query.mesh(), coarsest, options);
  return build_levels(query, coarsest, options);
}

}  // namespace reliefseg
