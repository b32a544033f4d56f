#pragma once

#include <span>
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

/// Connected regions of equal label: vertices joined by edges whose ends carry the same label.
struct Regions {
  VertexData<Index> vertex_region;  ///< 0 .. count-1
  Index count = 0;
};
/// \throw InvalidInput if there is not one label per vertex.
Regions label_regions(const SurfaceMesh& mesh, std::span<const int> labels);

/// Connected regions of equal label over faces: faces joined by edges whose two faces carry
/// the same label. Region ids follow the faces' order of their first face.
struct FaceRegions {
  FaceData<Index> face_region;  ///< 0 .. count-1
  Index count = 0;
};
/// \throw InvalidInput if there is not one label per face.
FaceRegions label_face_regions(const SurfaceMesh& mesh, std::span<const int> labels);

}  // namespace reliefseg
