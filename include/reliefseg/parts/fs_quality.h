#pragma once

#include "reliefseg/parts/fs_remeshing.h"

namespace reliefseg {

/// Summary of a distribution.
struct Distribution {
  double min = 0, p5 = 0, median = 0, mean = 0, max = 0;
};

/// How well a feature-sensitive mesh does its job (paper 001 §3): triangle shape in R^6 (where
/// it should be near-equilateral) and in R^3, edge lengths, and distance to the input.
struct FsMeshQuality {
  /// Triangle quality 4 sqrt(3) A / (l1^2 + l2^2 + l3^2): 1 for an equilateral triangle, 0 for
  /// a degenerate one, in R^6 and in R^3.
  Distribution quality_r6, quality_r3;
  Distribution edge_length_r6;  ///< scaled model units, as FsRemeshing::target_length
  double mean_edge_length = 0;  ///< R^3, model units
  /// One-sided Hausdorff distance from the mesh to the input (model units), sampled at the
  /// vertices, edge midpoints and face centroids (the vertices lie on the input).
  double hausdorff = 0;
  /// The other way: the largest distance from an input vertex to the mesh.
  double hausdorff_input_to_mesh = 0;
};

/// \throw InvalidInput if either mesh has no faces.
FsMeshQuality fs_mesh_quality(const SurfaceMesh& input, const FsMesh& mesh);
/// The same on the mesh `input` searches, sharing its tree.
FsMeshQuality fs_mesh_quality(const ClosestPointQuery& input, const FsMesh& mesh);

}  // namespace reliefseg
