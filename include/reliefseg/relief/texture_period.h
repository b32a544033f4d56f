#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

struct TexturePeriodOptions {
  std::size_t samples_per_spot = 600;  ///< vertices of each spot whose pairs are measured
  std::uint64_t seed = 1;              ///< of that sample
};

/// The background texture's scale, measured on the user's background spots.
struct TexturePeriod {
  double period = 0;         ///< model units; 0 when the spots show none
  double lag = 0;            ///< where the height structure function peaks (or levels off)
  bool peaked = false;       ///< a first maximum was found (a regular texture), not a plateau
  std::size_t spots = 0;     ///< connected groups of spot vertices measured
  std::size_t pairs = 0;     ///< vertex pairs behind the estimate
  double spot_diameter = 0;  ///< the largest in-plane distance of a measured pair
};

/// Estimates the period of the texture on the background spots `background` (their vertices;
/// each connected group is a spot). Per spot, the heights over a least-squares quadric in the
/// spot's principal frame (the base's own curvature removed), and the height structure
/// function S(d) = mean (z_p - z_q)^2 over pairs of vertices d apart in that frame, pooled over
/// the spots. A regular texture's S has its first maximum near 0.61 periods (where the
/// isotropic average of a periodic correlation, J0(2 pi d / P), has its first minimum); a
/// stochastic one rises to a plateau at about its correlation length, taken where S first
/// reaches 90% of its largest value, over the same 0.61. The measure needs spots wider than
/// that lag and about 4 vertices a period; each spot's pairs come from a random sample of
/// its vertices, and another sample moved one random scene's estimate from 6.1 to 7.8 mm
/// (docs/classification.md has its accuracy on held-out scenes).
/// Spots of fewer than 30 vertices are skipped; no spot left gives period 0.
TexturePeriod estimate_texture_period(const SurfaceMesh& mesh, std::span<const Vertex> background,
                                      const TexturePeriodOptions& options = {});

}  // namespace reliefseg
