#pragma once

#include <span>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// Keeps the relief regions the user marked: a connected relief region (through mesh edges)
/// holding no relief spot vertex becomes background. Removes the isolated false detections a
/// per-vertex classifier leaves (a flat patch between pits, a texture-free corner); a relief of
/// several parts needs a spot on each part. Background regions are left alone (the counter of
/// an 'R' is background with no spot of its own). A relief region within `max_gap` (model
/// units, along mesh edges) of a kept one is kept too, and so on from it: the classifier's
/// errors lie in a band up to about r/2 wide along the relief's boundary, and such a band can
/// cut a thin part (an arm) off the part its spot is on.
/// \throw InvalidInput if there is not one 0/1 label per vertex, a spot vertex is unknown or
///        `max_gap` is negative or not finite.
std::vector<int> keep_marked_regions(const SurfaceMesh& mesh, std::span<const int> labels,
                                     std::span<const Vertex> relief_spots, double max_gap = 0);

}  // namespace reliefseg
