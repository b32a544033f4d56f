#pragma once

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

enum class SmoothingScheme {
  Laplacian,  ///< paper 000 eq. 17: every vertex moves to the mean of its neighbours
  Taubin,     ///< Taubin's lambda|mu pair (lambda = 0.5, mu = -0.53): much less shrinkage
};

struct SmoothingOptions {
  SmoothingScheme scheme = SmoothingScheme::Laplacian;
  int iterations = 10;  ///< Taubin: one lambda and one mu step each
};

/// The mesh smoothed by uniform-weight umbrella steps (paper 000 §5.1, eq. 17), its topology
/// untouched so that a face and barycentric coordinates name the same point on both meshes.
/// Interior vertices move by lambda times the mean of (v' - v) over their 1-ring; boundary
/// vertices over their two boundary neighbours only, so the boundary is smoothed as a curve and
/// does not pull the surface in. Isolated vertices stay put.
/// \throw InvalidInput if iterations is negative.
SurfaceMesh smooth_mesh(const SurfaceMesh& mesh, const SmoothingOptions& options = {});

/// The default number of smoothing iterations for texture of scale `texture_radius` on a mesh
/// of mean edge length `mean_edge`: the umbrella step spreads a vertex over about
/// mean_edge * sqrt(iterations / 2), and (r / mean_edge)^2 / 8 iterations spread it over r / 4
/// (10 iterations when r is 9 edges), clamped to [5, 40].
int default_smoothing_iterations(double texture_radius, double mean_edge);

}  // namespace reliefseg
