#include "reliefseg/core/surface_point.h"

namespace reliefseg {

Vec3 position(const SurfaceMesh& mesh, const SurfacePoint& point) {
  return interpolate(mesh, mesh.positions(), point);
}

Vertex nearest_vertex(const SurfaceMesh& mesh, const SurfacePoint& point) {
  const auto corners = mesh.face_vertices(point.face);
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (point.bary[k] > point.bary[best]) best = k;
  }
  return corners[std::size_t(best)];
}

SurfacePoint surface_point(const SurfaceMesh& mesh, Vertex v) {
  for (Halfedge h : mesh.outgoing_halfedges(v)) {
    if (mesh.is_boundary(h)) continue;
    const Face f = mesh.face(h);
    const auto corners = mesh.face_vertices(f);
    Vec3 bary = Vec3::Zero();
    for (int i = 0; i < 3; ++i) bary[i] = corners[i] == v ? 1.0 : 0.0;
    return {f, bary};
  }
  return {};
}

Vec3 barycentric_coordinates(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, w = c - a, d = p - a;
  const double uu = u.dot(u), uw = u.dot(w), ww = w.dot(w);
  const double du = d.dot(u), dw = d.dot(w);
  const double det = uu * ww - uw * uw;
  if (!(det > 1e-300)) return Vec3::Constant(1.0 / 3.0);
  const double beta = (ww * du - uw * dw) / det;
  const double gamma = (uu * dw - uw * du) / det;
  return {1 - beta - gamma, beta, gamma};
}

}  // namespace reliefseg
