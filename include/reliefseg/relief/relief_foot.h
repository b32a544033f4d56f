#pragma once

#include <span>
#include <vector>

#include "reliefseg/relief/contour.h"

namespace reliefseg {

struct FootOptions {
  /// The cross-section is fitted from this many mean edge lengths on the relief's side of the
  /// contours to `outer` on the background's.
  double inner = 1;
  double outer = 2;
  /// The farthest the contours move, in mean edge lengths; 0 = they stay where they are.
  double max_shift = 1;
};

/// How far a relief's contours lie up its wall from the foot.
struct FootEstimate {
  double shift = 0;              ///< model units, >= 0: how far to move the contours outwards
  double onset = 0;              ///< the fitted onset, model units (+ = beyond the contours)
  std::size_t profile_bins = 0;  ///< bins of the cross-section that held enough vertices
};

/// Where the relief leaves the background, from its mean cross-section across contours that
/// follow the wall (after the contour optimisation, paper 000 §4.3.2). The optimisation puts
/// a contour where the integral planarity peaks; on a wall that rounds into the background
/// (any smooth fillet) that peak lies up the fillet's concave part, inside the foot: 0.3-0.7
/// mean edge lengths on reliefseg's scenes (docs/snakes.md). Around up to 64 snaxels per
/// contour, the vertices within geodesic distance 1.5 h are placed by their signed distance d
/// from the contours (relief/contour_region.h) and their height z over the plane of those with
/// d beyond h / 2 on the background's side (through their centroid, normal to their mean
/// vertex normal); the medians of z in bins of 0.2 mean
/// edge lengths over [-inner, outer] form the cross-section, fitted by a hinge
/// z = c + a max(0, d0 - d) (least squares over d0 on a grid of 0.025 edge lengths). The
/// shift is d0 clamped to [0, max_shift] edge lengths: 0 where the fitted rise over the
/// relief's side is under 5% of h, or fewer than 8 bins hold 5 vertices.
/// \throw InvalidInput if h is not positive or the options are negative, or as
///        signed_contour_distance.
FootEstimate estimate_foot(const SurfaceContext& at, std::span<const Contour> contours,
                           double relief_height, const FootOptions& options = {});

/// Moves every snaxel `distance` across its curve away from its contour's side (towards the
/// background), in the tangent plane and back onto the surface, less where the curve bends
/// that way more tightly (at most half the local radius, so the curve stays simple), then
/// resamples each curve to the mean edge length.
/// \throw InvalidInput if distance is negative, or as snaxel_frames.
std::vector<Contour> move_across(const SurfaceContext& at, std::span<const Contour> contours,
                                 double distance);

}  // namespace reliefseg
