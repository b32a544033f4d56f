#pragma once

#include <span>
#include <vector>

#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg {

/// Signed distance of every vertex to its nearest contour, positive on the relief side. The
/// side of a point is that of the nearest point on the contour's segments, by the segment's
/// direction across the curve towards `sides[k]` (the side snake k moved into), averaged over
/// the two segments at a snaxel (a pseudo-normal, so points nearest a corner are placed
/// right). Closed contours thus bound what they enclose; open ones, with the mesh boundary,
/// the part on their side. Vertices of connected components that no contour lies on are on
/// the background side (negative).
/// \throw InvalidInput if there are no contours, a contour has fewer than 2 snaxels, the side
///        count differs, or a side is Enclosed or Outside for an open contour.
VertexData<double> signed_contour_distance(const SurfaceMesh& mesh,
                                           const std::vector<SnakeCurve>& contours,
                                           std::span<const SnakeSide> sides);

/// The same at the vertices `at` only, in their order, by the nearest contour alone (without
/// the rule for components: for vertices near the contours).
std::vector<double> signed_contour_distance(const SurfaceMesh& mesh,
                                            const std::vector<SnakeCurve>& contours,
                                            std::span<const SnakeSide> sides,
                                            std::span<const Vertex> at);

/// The relief region the contours bound (paper 000 §4.3's output): 1 where the signed contour
/// distance is not negative (a vertex on a contour counts as relief, as in cut_along_zero_set),
/// 0 elsewhere. \throw InvalidInput as signed_contour_distance.
std::vector<int> contour_region(const SurfaceMesh& mesh, const std::vector<SnakeCurve>& contours,
                                std::span<const SnakeSide> sides);

/// Which contours are holes of the relief: the closed ones inside an odd number of the other
/// closed contours (the counter of a letter, the gap between a figure's legs and the ground it
/// stands on), whose relief lies outside them, so their snakes move outwards
/// (SnakeSide::Outside). Nesting is tested at each contour's first snaxel, by the signed
/// distance above. Open contours are not holes.
std::vector<bool> hole_contours(const SurfaceMesh& mesh, const std::vector<SnakeCurve>& contours);

}  // namespace reliefseg
