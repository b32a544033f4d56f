#pragma once

#include <cstdint>

#include "shapes.h"

namespace reliefseg::synth_detail {

/// Displacement of the background texture at p along the base normal, in millimetres
/// (negative = into the surface), the pattern turned by the spec's texture angle. `seed` places
/// the stochastic pits and the noise.
double texture_height(const SceneSpec& spec, const Vec2& p, std::uint64_t seed);

/// A regular grid of paraboloid caps of radius 0.38 period: dimples (negative depth) or bumps.
double cap_grid(const Vec2& p, double period, double depth);

/// For TwoTextures: whether p lies in the upper region (the 'sky'); the lower is the 'floor'.
bool in_upper_region(const Vec2& p);

}  // namespace reliefseg::synth_detail
