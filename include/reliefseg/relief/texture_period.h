#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "reliefseg/core/annotations.h"
#include "reliefseg/relief/contour.h"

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

/// The period measured where the user gives no background spot, on the background beside each
/// closed contour round a relief (not a hole's, whose background is hemmed in by the relief's
/// walls): 8 discs centred at evenly spaced points on it (Euclidean, reached without
/// leaving the disc; texture/neighbourhoods.h), each less its vertices on the relief's side of
/// the contours (contour_region.h), each a spot. The user draws the contours off the relief, so
/// what is left is background, near the relief whatever else the scan holds. How large the discs
/// must be against the period is not known beforehand, so six radii are tried, 1/320 to 1/10 of the
/// contour's length a factor 2 apart, smallest first, and the first reading taken that peaks (a
/// regular texture) and whose spots span at least 5 of its periods: smaller spots read short, as
/// their quadric takes up part of the texture (on random scenes spans of 0.5-2.5 periods read
/// 0.3-0.9 of the period). Chosen on random scenes 1-40 at 57k vertices (19 of the 35 with
/// closed contours got a reading, at 0.78-1.12 of the true period); on held-out seeds
/// 10001-10040, 18 of 30 did, at 0.80-1.27 (docs/large_scans.md). Stochastic textures (no
/// peak) and contours shorter than 25 periods (the largest discs then span fewer than 5) get
/// none (period 0), as do open contours: their relief's side is known only once the texture
/// is smoothed away (smoothed_boundary.h).
/// \throw InvalidInput as check_curves (core/annotations.h).
TexturePeriod texture_period_beside(const SurfaceContext& at, std::span<const Curve> contours,
                                    const TexturePeriodOptions& options = {});

}  // namespace reliefseg
