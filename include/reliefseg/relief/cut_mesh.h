#pragma once

#include "reliefseg/core/mesh_builder.h"

namespace reliefseg {

/// The two sides of a mesh cut along a curve.
struct CutMeshes {
  BuiltMesh relief;      ///< where the field is positive (or zero)
  BuiltMesh background;  ///< where it is negative
};

/// Cuts the mesh along the zero set of a per-vertex field (e.g. relief/contour_region.h's
/// signed contour distance), so that each side's boundary there is the curve itself: every
/// face whose corners differ in sign is split at the points where the field, linear along its
/// edges, crosses zero (marching triangles: a triangle on the lone corner's side, two on the
/// other's). Crossing points are shared by the faces around their edge, so both sides are
/// manifold where the input is; a crossing very near a corner leaves a sliver face, reported
/// by the builder as degenerate. A side with no face is an empty mesh.
/// \throw InvalidInput if there is not one finite value per vertex.
CutMeshes cut_along_zero_set(const SurfaceMesh& mesh, const VertexData<double>& field);

}  // namespace reliefseg
