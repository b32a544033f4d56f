#pragma once

#include <span>
#include <vector>

#include "reliefseg/relief/contour.h"
#include "reliefseg/snake/energy_terms.h"

namespace reliefseg {

struct WallOptions {
  /// How far across the curve the wall is looked for, in h; 0 = the contours stay where they
  /// are.
  double reach = 4;
  double level = 0.5;  ///< the height, in h, that a relief's wall reaches and a texture does not
  int window = 2;      ///< the moves are median-filtered over 2 window + 1 snaxels
  /// The evolution onto the wall: deflation 2 carries a contour down the narrow strips the
  /// walks open, against its tension.
  SnakeWeights weights{.deflation = 2};
  double stop = 3;  ///< weight of the field that stops it at the open surface's edge
};

/// The contours moved onto the relief's wall, and how many snaxels were off it.
struct WallMove {
  std::vector<Contour> contours;
  std::size_t snaxels = 0;    ///< in all
  std::size_t off_wall = 0;   ///< whose first height peak across the curve is under the level
  std::size_t moved = 0;      ///< the snaxels sent on to the wall
  std::vector<bool> changed;  ///< per contour: whether it moved
  /// Per contour: its evolution onto the wall (no iterations where it did not evolve).
  std::vector<EvolutionReport> reports;
};

/// Moves the contours that the optimisation (paper 000 §4.3.2) left at the feet of texture
/// bumps beside the relief, not at the relief's own wall, in to the wall. Where the
/// classifier's halo wraps the bumps next to the relief, the coarse contour does too, and the
/// integral planarity then peaks at the bumps' feet as it does at the relief's, so the
/// optimisation settles there (docs/snakes.md). From each snaxel the surface is walked across
/// the curve, into its contour's side, for up to `reach` h (and no farther than the mesh's
/// extent), and its height taken over the
/// plane of the background round the snaxel (through the centroid of the vertices within
/// 1.5 h and beyond h / 2 on the background's side of the contours, normal to their mean
/// vertex normal; sign-flipped for an engraving). A snaxel whose first peak of height (the
/// height before it falls by 0.1 h) is under `level` h is off the wall; if its walk reaches
/// `level` h, it is sent on by how much farther along its walk that is than the median over
/// the snaxels on the wall, median-filtered along the curve over 2 window + 1 snaxels (a lone
/// snaxel off the wall is not sent on). A snaxel on the wall is sent on likewise when its walk
/// stays under 0.2 h until it is `halo` mean edge lengths farther from the level than the
/// median (a flat stretch of a classifier's halo that the optimisation's attraction did not
/// cross; a thin part's wall rises all along); `halo` 0 = never. Each contour with a snaxel
/// sent on is resampled to the mean edge length and evolves (snake/snake_evolution.h) over the
/// surface those walks cross, widened by an edge length, and stops at its edge, so it stays
/// simple and clear of the others; one that runs out anywhere by more than h beyond where it
/// was (a sharp tip can turn its inward direction round) is put back as it was.
/// \throw InvalidInput if h is not positive, halo or the options are negative, or as
///        snaxel_frames, signed_contour_distance and evolve_snake.
WallMove move_onto_walls(const SurfaceContext& at, std::span<const Contour> contours,
                         double relief_height, double halo, const WallOptions& options = {});

}  // namespace reliefseg
