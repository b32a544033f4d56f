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
/// mean_edge * sqrt(iterations / 2), and (r / mean_edge)^2 / 12.5 iterations spread it over
/// r / 5 (5 iterations for the default r of 8 mean edges, the low end of the paper's 5-10),
/// clamped to [5, 40]. \throw InvalidInput unless both are positive.
int default_smoothing_iterations(double texture_radius, double mean_edge);

}  // namespace reliefseg
