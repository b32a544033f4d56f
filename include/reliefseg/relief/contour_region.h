#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "reliefseg/relief/contour.h"

namespace reliefseg {

/// Signed distance of every vertex to its nearest contour, positive on the relief side. The
/// side of a point is that of the nearest point on the contour's segments, by the segment's
/// direction across the curve towards the contour's side, averaged over
/// the two segments at a snaxel (a pseudo-normal, so points nearest a corner are placed
/// right). Closed contours thus bound what they enclose; open ones, with the mesh boundary,
/// the part on their side. Vertices of connected components that no contour lies on are on
/// the background side (negative).
/// \throw InvalidInput if there are no contours, a contour has fewer than 2 snaxels, or a side
///        is Enclosed or Outside for an open contour.
VertexData<double> signed_contour_distance(const SurfaceMesh& mesh,
                                           std::span<const Contour> contours);

/// The same at the vertices `at` only, in their order, by the nearest contour alone (without
/// the rule for components: for vertices near the contours).
std::vector<double> signed_contour_distance(const SurfaceMesh& mesh,
                                            std::span<const Contour> contours,
                                            std::span<const Vertex> at);

/// The relief region the contours bound (paper 000 §4.3's output): 1 where the signed contour
/// distance is not negative (a vertex on a contour counts as relief, as in cut_along_zero_set),
/// 0 elsewhere. \throw InvalidInput as signed_contour_distance.
std::vector<int> contour_region(const SurfaceMesh& mesh, std::span<const Contour> contours);

/// How far the region's boundary (the zero set of `distance`, the contours' signed distance,
/// specks moved or not) runs away from the contours: the length of the zero set of its linear
/// interpolation over the faces whose corners all lie farther than `clearance` from every
/// contour. The boundary should be the contours; elsewhere nothing drew it: two contours'
/// sides contradict each other (of a band's open contours, one with the relief towards the
/// other and one away from it: the region flips halfway between them), a contour folded (a
/// wedge of the wrong side flares out from its fold), or an open contour stops short of the
/// border (the boundary runs on past its end).
double boundary_off_contours(const SurfaceMesh& mesh, const VertexData<double>& distance,
                             double clearance);

/// Which contours are holes of the relief: the closed ones inside an odd number of the other
/// closed contours (the counter of a letter, the gap between a figure's legs and the ground it
/// stands on), whose relief lies outside them, so their snakes move outwards
/// (SnakeSide::Outside). Nesting is tested at each contour's first snaxel, by the signed
/// distance above (with the context's vertex normals). Open contours are not holes.
std::vector<bool> hole_contours(const SurfaceContext& at, std::span<const SnakeCurve> contours);

/// The first closed contour whose side contradicts how the contours nest, if any: a hole's
/// (Outside) that is not inside an odd number of the other closed contours, or one round a
/// relief (Enclosed) that is. The region of such contours is not what they bound: a contour
/// round a relief that shrank past the contour of its hole leaves that one nearest to the
/// vertices beyond, and those on its outer side count as relief.
std::optional<std::size_t> misnested_contour(const SurfaceContext& at,
                                             std::span<const Contour> contours);

/// The holes' contours (Outside) that enclose less area than a square of `at.edge` (about two
/// faces; about their mean normal): they collapsed instead of moving out to the hole's wall,
/// and the holes they were drawn in are not left out of the region. By area, not by the
/// region: a sliver's pseudo-normals put points far from it on either side.
std::vector<std::size_t> collapsed_holes(const SurfaceContext& at,
                                         std::span<const Contour> contours);

/// The user's contours as snakes of `segment_length` on the surface (initial_snake,
/// snake/snake_curve.h), each with the side its relief lies on: Outside for a hole
/// (hole_contours), Enclosed for the other closed ones, `open_side(snake)` for an open one.
/// \throw InvalidInput as initial_snake.
std::vector<Contour> initial_contours(const SurfaceContext& at, std::span<const Curve> contours,
                                      double segment_length,
                                      const std::function<SnakeSide(const SnakeCurve&)>& open_side);

}  // namespace reliefseg
