#include "reliefseg/relief/contour.h"

#include "reliefseg/core/geometry.h"

namespace reliefseg {

std::vector<SnakeCurve> curves_of(std::span<const Contour> contours) {
  std::vector<SnakeCurve> curves;
  curves.reserve(contours.size());
  for (const Contour& c : contours) curves.push_back(c.curve);
  return curves;
}

SurfaceContext::SurfaceContext(const SurfaceMesh& mesh)
    : mesh(mesh),
      surface(mesh),
      normals(vertex_normals(mesh)),
      edge(mean_edge_length(mesh)),
      extent(bounding_box(mesh).diagonal().norm()) {}

}  // namespace reliefseg
