#pragma once

#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// The boundary loops of the mesh, each as its boundary halfedges in order (next of one is the
/// following one); the loops follow the orientation of the boundary halfedges.
std::vector<std::vector<Halfedge>> boundary_loops(const SurfaceMesh& mesh);

/// Connected components through edges. Isolated vertices are components of their own.
struct Components {
  VertexData<Index> vertex_component;  ///< 0 .. count-1
  FaceData<Index> face_component;
  Index count = 0;
};
Components connected_components(const SurfaceMesh& mesh);

}  // namespace reliefseg
