#pragma once

#include <Eigen/Core>

#include "reliefseg/synth/relief_scene.h"

namespace reliefseg::synth_detail {

using Vec2 = Eigen::Vector2d;

/// Width and height of every scene's parameter patch, in millimetres.
inline constexpr double kPatchWidth = 100.0;
inline constexpr double kPatchHeight = 70.0;

/// Signed distance (approximate away from the outline) from p to the relief outline in the
/// parameter plane: negative inside the relief.
double shape_distance(ReliefShape shape, const Vec2& p);

/// Whether the shape crosses the whole patch (its outline is open, ending on the border).
inline bool crosses_patch(ReliefShape shape) {
  return shape == ReliefShape::Band;
}

}  // namespace reliefseg::synth_detail
