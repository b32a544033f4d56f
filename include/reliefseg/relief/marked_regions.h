#pragma once

#include <span>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// Keeps the relief regions the user marked: a connected relief region (through mesh edges)
/// holding no relief spot vertex becomes background. Removes the isolated false detections a
/// per-vertex classifier leaves (a flat patch between pits, a texture-free corner); a relief of
/// several parts needs a spot on each part. Background regions are left alone (the counter of
/// an 'R' is background with no spot of its own).
/// \throw InvalidInput if there is not one 0/1 label per vertex or a spot vertex is unknown.
std::vector<int> keep_marked_regions(const SurfaceMesh& mesh, std::span<const int> labels,
                                     std::span<const Vertex> relief_spots);

}  // namespace reliefseg
