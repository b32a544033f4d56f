#include "reliefseg/parts/fs_embedding.h"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/texture/local_properties.h"

namespace reliefseg {

namespace {

/// The vertices within two edges of v, v excluded; `mark` is all kInvalidIndex on entry and on
/// return.
void two_ring(const SurfaceMesh& mesh, Vertex v, std::vector<Vertex>& ring,
              std::vector<Index>& mark) {
  ring.clear();
  mark[v.idx()] = v.idx();
  for (Vertex a : mesh.one_ring(v)) {
    if (mark[a.idx()] != v.idx()) ring.push_back(a), mark[a.idx()] = v.idx();
  }
  const std::size_t first = ring.size();
  for (std::size_t i = 0; i < first; ++i) {
    for (Vertex b : mesh.one_ring(ring[i])) {
      if (mark[b.idx()] != v.idx()) ring.push_back(b), mark[b.idx()] = v.idx();
    }
  }
  mark[v.idx()] = kInvalidIndex;
  for (Vertex a : ring) mark[a.idx()] = kInvalidIndex;
}

}  // namespace

Vec6 FsEmbedding::point(const SurfaceMesh& mesh, const SurfacePoint& p) const {
  return interpolate(mesh, points, p);
}

Vec6 FsEmbedding::point(const Vec3& position, const Vec3& normal) const {
  Vec6 x;
  x << scale * (position - origin), sensitivity * normal;
  return x;
}

FsEmbedding fs_embedding(const SurfaceMesh& mesh, const FsEmbeddingOptions& options) {
  if (mesh.n_faces() == 0) throw InvalidInput("feature-sensitive embedding: the mesh has no faces");
  if (!(options.sensitivity >= 0) || !std::isfinite(options.sensitivity)) {
    throw InvalidInput(
        fmt::format("feature-sensitive embedding: sensitivity w = {} must be finite and >= 0",
                    options.sensitivity));
  }
  const Eigen::AlignedBox3d box = bounding_box(mesh);
  const double side = box.sizes().maxCoeff();
  if (!(side > 0)) throw InvalidInput("feature-sensitive embedding: the mesh has zero extent");

  FsEmbedding e;
  e.origin = box.min();
  e.scale = 1.0 / side;
  e.sensitivity = options.sensitivity;
  e.normals = vertex_normals(mesh, NormalWeighting::Angle);
  if (options.normals == FsNormals::QuadricFit) {
    e.estimate = FsNormals::QuadricFit;
    VertexData<Vec3> fitted(mesh, Vec3::Zero());
    const auto n = std::ptrdiff_t(mesh.n_vertices());
    detail::ParallelErrors errors;
#pragma omp parallel
    {
      std::vector<Vertex> ring;
      std::vector<Index> mark(mesh.n_vertices(), kInvalidIndex);
#pragma omp for schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        errors.run([&] {
          // The normal of the paraboloid fitted to the 2-ring at its apex; the 1-ring normal
          // where the fit has no linear terms (fewer than 6 neighbours) or fails.
          const Vertex v{Index(i)};
          two_ring(mesh, v, ring, mark);
          const std::optional<Paraboloid> f = fit_paraboloid(mesh, e.normals, v, ring);
          fitted[v] =
              f ? Vec3((e.normals[v] - f->d * f->t1 - f->e * f->t2).normalized()) : e.normals[v];
        });
      }
    }
    errors.rethrow();
    e.normals = std::move(fitted);
  }
  e.points = VertexData<Vec6>(mesh);
  for (Vertex v : mesh.vertices()) e.points[v] = e.point(mesh.position(v), e.normals[v]);
  return e;
}

EdgeData<double> fs_edge_lengths(const SurfaceMesh& mesh, const FsEmbedding& embedding) {
  EdgeData<double> lengths(mesh);
  for (Edge e : mesh.edges()) {
    const Halfedge h = mesh.halfedge(e, 0);
    lengths[e] =
        (embedding.points[mesh.to_vertex(h)] - embedding.points[mesh.from_vertex(h)]).norm();
  }
  return lengths;
}

double triangle_area(const Vec6& a, const Vec6& b, const Vec6& c) {
  const Vec6 u = b - a, w = c - a;
  const double gram = u.squaredNorm() * w.squaredNorm() - std::pow(u.dot(w), 2);
  return 0.5 * std::sqrt(std::max(gram, 0.0));
}

}  // namespace reliefseg
