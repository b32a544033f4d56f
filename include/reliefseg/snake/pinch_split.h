#pragma once

#include <functional>
#include <vector>

#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg {

/// Splits a closed snake that moves into what it encloses where it has pinched itself: where
/// two stretches of it, facing each other, run within `gap` of each other with background
/// between them (`background(p)` at their midpoint). A snake cannot change its topology by
/// moving, so one contour drawn around two reliefs (two letters) shrinks onto both and joins
/// them by a double strand across the background between them; here the strand is dropped
/// and each side closed across its end. A split is made only where `keep(part)` holds for
/// both parts (each encloses relief). The parts are split again until no pinch is left; each
/// part keeps at least 6 snaxels. Pinches are tried nearest first, at most 8 per curve.
/// \throw InvalidInput if the curve is open or gap is not positive.
std::vector<SnakeCurve> split_pinches(const SnakeCurve& curve, const SurfaceMesh& mesh,
                                      const VertexData<Vec3>& vertex_normals, double gap,
                                      const std::function<bool(const Vec3&)>& background,
                                      const std::function<bool(const SnakeCurve&)>& keep);

}  // namespace reliefseg
