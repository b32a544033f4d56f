#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "reliefseg/synth/relief_scene.h"

namespace reliefseg::synth_detail {

using Vec2 = Eigen::Vector2d;

/// Width and height of every scene's parameter patch, in millimetres.
inline constexpr double kPatchWidth = 100.0;
inline constexpr double kPatchHeight = 70.0;

/// The parameter patch [0, kPatchWidth] x [0, kPatchHeight] as a jittered grid of about
/// `vertices` vertices with random diagonals (the usual range-scan triangulation), in z = 0.
SurfaceMesh make_patch(std::size_t vertices, std::uint64_t seed);

/// The base surface over the parameter patch: a point and its unit normal.
struct BasePoint {
  Vec3 position, normal;
};

/// The base surface at parameter point p: the plane z = 0, a cylinder of radius 35 about y
/// (unrolled isometrically), a vase of radius 30 +- 6 along y, or a height field of waves
/// 120-160 mm long and up to 8 mm high over the plane.
BasePoint base_point(SceneBase base, const Vec2& p);

/// Signed distance (approximate away from the outline) from p to the relief outline in the
/// parameter plane: negative inside the relief.
double shape_distance(ReliefShape shape, const Vec2& p);

}  // namespace reliefseg::synth_detail
