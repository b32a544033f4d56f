#pragma once

#include <span>

#include "reliefseg/snake/energy_terms.h"

namespace reliefseg {

/// Which side of the curve a snake moves into.
enum class SnakeSide {
  Enclosed,  ///< closed curves: the side they enclose (about the mean surface normal)
  Outside,   ///< closed curves: the side outside them (a contour in a hole of the relief)
  Left,      ///< the left of the direction of travel, seen from outside the surface
  Right,
};

/// The frame of every snaxel. \throw InvalidInput if side is Enclosed or Outside for an open
///        curve.
std::vector<SnaxelFrame> snaxel_frames(const SnakeCurve& curve, const SurfaceMesh& mesh,
                                       const VertexData<Vec3>& vertex_normals, SnakeSide side);

struct EvolutionOptions {
  double segment_length = 0;  ///< target segment length, model units (> 0)
  double step = 0;            ///< spacing of candidate positions; 0 = segment_length / 2
  int candidates = 2;         ///< candidate positions on each side of a snaxel
  SnakeSide side = SnakeSide::Enclosed;
  int max_iterations = 400;
  double converged_moves = 0.01;  ///< converged when at most this fraction of snaxels moves
  /// Other curves on the same surface (a relief's other contours) that the snake keeps as
  /// clear of as of itself, so that contours never cross one another.
  std::span<const SnakeCurve> obstacles;
};

struct EvolutionReport {
  int iterations = 0;
  bool converged = false;
  std::size_t moves = 0;  ///< snaxels that moved in the last iteration
  double seconds = 0;     ///< wall-clock time of the evolution
};

/// Greedy snake evolution (paper 000 §4.3; Williams and Shah's greedy algorithm): each
/// iteration visits the snaxels in order and moves each to the candidate position, across the
/// curve in the tangent plane and projected back onto the surface, of least weighted total
/// energy (staying put unless a candidate is strictly better). Every snaxel's candidates are
/// found in parallel at the start of the iteration, and found again for a snaxel whose
/// neighbours' moves since have turned its inward direction by more than 1.8 degrees (the
/// result does not depend on the threads). A candidate whose two new segments would come
/// within a quarter segment of a segment of the curve they do not touch, or of the obstacles,
/// is skipped, so the curve stays simple and off the others. The ends of an open snake that
/// lie on the mesh boundary slide along it, never more than a step ahead of their neighbour
/// along the slide; when the evolution stops, a run of three or more snaxels from an end within
/// 1.5 segments of the boundary is cut off and the end put on the boundary next to the run's
/// last snaxel. The curve is resampled to the segment length after every iteration.
/// Stops when at most `converged_moves` of the snaxels moved, when the moves' net advance
/// across the curve stayed under 2% of a step per snaxel in each of 10 iterations or over the
/// last 10 together (both converged), or after `max_iterations`.
/// \throw InvalidInput if segment_length is not positive, candidates < 1, the curve has fewer
///        than 3 (closed) or 2 (open) snaxels, or side is Enclosed or Outside for an open
///        curve.
EvolutionReport evolve_snake(SnakeCurve& curve, const SurfaceMesh& mesh,
                             const ClosestPointQuery& surface,
                             const VertexData<Vec3>& vertex_normals,
                             std::span<EnergyTerm* const> terms, const EvolutionOptions& options);

}  // namespace reliefseg
