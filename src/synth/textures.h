#pragma once

#include <cstdint>

#include "shapes.h"

namespace reliefseg::synth_detail {

/// Displacement of the background texture at p along the base normal, in millimetres
/// (negative = into the surface). `seed` places the stochastic pits.
double texture_height(const SceneSpec& spec, const Vec2& p, std::uint64_t seed);

/// For TwoTextures: whether p lies in the upper region (the 'sky'); the lower is the 'floor'.
bool in_upper_region(const Vec2& p);

}  // namespace reliefseg::synth_detail
