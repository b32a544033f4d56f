#pragma once

#include <span>

#include "reliefseg/snake/snake_curve.h"

namespace reliefseg {

/// Estimates the relief height h from the step across a snake lying near the relief's foot
/// (paper 000 §4.3.2 uses h for the segment length, the planarity ball and the attraction
/// reach). Around each snaxel, the vertices within geodesic distance `radius` are split by
/// their classification label; a least-squares plane is fitted to the background ones (its
/// normal oriented like their vertex `normals`), and the snaxel's step is the 90th percentile
/// of the relief vertices' offsets from that plane (its top rather than its wall; the 10th
/// for an engraving). h is the median step over the snaxels (at most 64, evenly spread) whose
/// balls hold at least 10
/// vertices of each class; signed, negative for an engraving. On a curved base the plane's
/// sagitta over `radius` biases it.
/// \throw InvalidInput if radius is not positive, there is not one 0/1 label per vertex, or no
///        snaxel sees both classes.
double estimate_relief_height(const SnakeCurve& snake, const SurfaceMesh& mesh,
                              std::span<const int> labels, const VertexData<Vec3>& normals,
                              double radius);

}  // namespace reliefseg
