#include "reliefseg/relief/contour.h"

#include "reliefseg/core/geometry.h"

namespace reliefseg {

std::vector<SnakeCurve> curves_of(std::span<const Contour> contours) {
  std::vector<SnakeCurve> curves;
  curves.reserve(contours.size());
  for (const Contour& c : contours) curves.push_back(c.curve);
  return curves;
}

namespace {

/// A vertex of the face nearest to each of the contours' points.
std::vector<Vertex> vertices_under(const ClosestPointQuery& surface,
                                   std::span<const Curve> contours) {
  std::vector<Vertex> under;
  for (const Curve& c : contours) {
    for (const Vec3& p : c.points) {
      under.push_back(surface.mesh().face_vertices(surface.closest(p).point.face)[0]);
    }
  }
  return under;
}

}  // namespace

SurfaceContext::SurfaceContext(const SurfaceMesh& mesh, std::span<const Curve> contours)
    : mesh(mesh),
      surface(mesh),
      normals(vertex_normals(mesh)),
      edge(mean_edge_length(mesh, vertices_under(surface, contours))),
      extent(bounding_box(mesh).diagonal().norm()) {}

}  // namespace reliefseg
