#pragma once

#include <span>
#include <vector>

#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg {

struct WallOptions {
  /// How far across the curve the wall is looked for, in h; 0 = the contours stay where they
  /// are.
  double reach = 4;
  double level = 0.5;  ///< the height, in h, that a relief's wall reaches and a texture does not
  int window = 2;      ///< the moves are median-filtered over 2 window + 1 snaxels
  /// A snaxel on the wall is sent on too when its walk crosses flat surface (under 0.2 h) to
  /// the wall for more than this many mean edge lengths beyond the median; 0 = never.
  double halo = 2;
};

/// The contours moved onto the relief's wall, and how many snaxels were off it.
struct WallMove {
  std::vector<SnakeCurve> curves;
  std::size_t snaxels = 0;    ///< in all
  std::size_t off_wall = 0;   ///< whose first height peak across the curve is under the level
  std::size_t moved = 0;      ///< the snaxels sent on to the wall
  std::vector<bool> changed;  ///< per contour: whether it moved
};

/// Moves the contours that the optimisation (paper 000 §4.3.2) left at the feet of texture
/// bumps beside the relief, not at the relief's own wall, in to the wall. Where the
/// classifier's halo wraps the bumps next to the relief, the coarse contour does too, and the
/// integral planarity then peaks at the bumps' feet as it does at the relief's, so the
/// optimisation settles there (docs/snakes.md, vase-bird). From each snaxel the surface is
/// walked across the curve, into the side its snake moved into, for up to `reach` h, and its
/// height taken over the plane of the background round the snaxel (through the centroid of
/// the vertices within 1.5 h and beyond h / 2 on the background's side of the contours,
/// normal to their mean vertex normal; sign-flipped for an engraving). A snaxel whose first
/// peak of height (the height before it falls by 0.1 h) is under `level` h is off the wall;
/// if its walk reaches `level` h, it is sent on by how much farther along its walk that is
/// than the median over the snaxels on the wall, median-filtered along the curve over
/// 2 window + 1 snaxels (a lone snaxel off the wall is not sent on). A snaxel on the wall is
/// sent on likewise when its walk stays under 0.2 h until it is `halo` mean edge lengths
/// farther from the level than the median (a flat stretch of the classifier's halo that the
/// optimisation's attraction did not cross; a thin part's wall rises all along). Each contour with
/// a snaxel sent on is resampled to `segment_length` and evolves (snake/snake_evolution.h: tension
/// 1, bending 0.3, deflation 2) over the surface those walks cross, widened by an edge length, and
/// stops at its edge, so it stays simple and clear of the others; one that runs out anywhere by
/// more than h beyond where it was (a sharp tip can turn its inward direction round) is put back as
/// it was. \throw InvalidInput if h or segment_length is not positive, the options are negative, or
///        as snaxel_frames, signed_contour_distance and evolve_snake.
WallMove move_onto_walls(const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                         const VertexData<Vec3>& normals, const std::vector<SnakeCurve>& contours,
                         std::span<const SnakeSide> sides, double relief_height,
                         double segment_length, const WallOptions& options = {});

}  // namespace reliefseg
