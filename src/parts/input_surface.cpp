#include "input_surface.h"

#include <Eigen/Dense>
#include <algorithm>
#include <limits>

namespace reliefseg::detail {

namespace {

std::vector<Halfedge> boundary_halfedges(const SurfaceMesh& mesh) {
  std::vector<Halfedge> out;
  for (Vertex v : mesh.vertices()) {
    if (mesh.is_boundary(v)) out.push_back(mesh.halfedge(v));
  }
  return out;
}

std::vector<Vec3> from_positions(const SurfaceMesh& mesh, const std::vector<Halfedge>& hs) {
  std::vector<Vec3> out;
  out.reserve(hs.size());
  for (Halfedge h : hs) out.push_back(mesh.position(mesh.from_vertex(h)));
  return out;
}

/// The surface point at parameter t along the boundary halfedge h, in the face beside it.
SurfacePoint on_boundary_halfedge(const SurfaceMesh& mesh, Halfedge h, double t) {
  const Halfedge inner = mesh.opposite(h);  // from to(h) to from(h), with a face
  const Face f = mesh.face(inner);
  const auto corners = mesh.face_vertices(f);
  Vec3 bary = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    if (corners[std::size_t(k)] == mesh.from_vertex(h)) bary[k] = 1 - t;
    if (corners[std::size_t(k)] == mesh.to_vertex(h)) bary[k] = t;
  }
  return {f, bary};
}

}  // namespace

InputSurface::InputSurface(const ClosestPointQuery& input, const FsEmbedding& embedding)
    : mesh_(input.mesh()),
      embedding_(embedding),
      query_(input),
      boundary_(boundary_halfedges(mesh_)),
      boundary_tree_(from_positions(mesh_, boundary_)) {}

SurfacePoint InputSurface::project_to_boundary(const Vec3& p) const {
  SurfacePoint best;
  double best_squared = std::numeric_limits<double>::infinity();
  for (const Neighbour& n : boundary_tree_.k_nearest(p, 4)) {
    const Halfedge out = boundary_[n.vertex.idx()];
    for (Halfedge h : {out, mesh_.prev(out)}) {
      const Vec3& a = mesh_.position(mesh_.from_vertex(h));
      const Vec3 d = mesh_.position(mesh_.to_vertex(h)) - a;
      const double dd = d.squaredNorm();
      const double t = dd > 0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
      const double squared = (a + t * d - p).squaredNorm();
      if (squared < best_squared) {
        best_squared = squared;
        best = on_boundary_halfedge(mesh_, h, t);
      }
    }
  }
  return best;
}

std::optional<InputSurface::PlanePoint> InputSurface::nearest_in_face_plane(
    const SurfacePoint& p, const Vec6& target) const {
  const auto [a, b, c] = mesh_.face_vertices(p.face);
  const auto& x6 = embedding_.points;
  Eigen::Matrix<double, 6, 2> f;
  f << x6[b] - x6[a], x6[c] - x6[a];
  const Eigen::Matrix2d gram = f.transpose() * f;
  if (!(gram.determinant() > 1e-12 * gram.squaredNorm())) return std::nullopt;
  const Eigen::Vector2d u = gram.ldlt().solve(f.transpose() * (target - x6[a]));
  const Vec3& xa = mesh_.position(a);
  return PlanePoint{xa + u[0] * (mesh_.position(b) - xa) + u[1] * (mesh_.position(c) - xa),
                    x6[a] + f * u};
}

}  // namespace reliefseg::detail
