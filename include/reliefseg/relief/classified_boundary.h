#pragma once

#include <optional>
#include <span>
#include <vector>

#include "reliefseg/relief/contour_optimisation.h"

namespace reliefseg {

/// The classification approach's coarse phase (paper 000 §4.3.1).
struct ClassifiedCoarseOptions {
  double coarse_segment = 0;  ///< coarse segment length; 0 = 0.9 h if h is given, else r / 2
  SnakeWeights weights;       ///< tension, bending and deflation
  double classification = 3;  ///< weight of E_f^c, eq. 14
  int max_iterations = 400;   ///< per contour
  /// A closed coarse contour that pinched itself between two reliefs within this many coarse
  /// segments is split there (snake/pinch_split.h) and its parts evolve on; 0 = never split.
  double pinch_gap = 0.75;
  /// The coarse contour stops where the labels change, and the classifier's boundary lies up
  /// to r/2 or more off the foot (docs/classification.md): the attraction reaches 2 h, not the
  /// paper's h, and the wall move sends on snaxels across a flat halo (docs/snakes.md).
  CoarseSpread spread{.reach = 2, .halo = 2};
};

/// The classification approach's boundary, or the check that refused its contours.
struct ClassifiedBoundary {
  ReliefBoundary boundary;  ///< empty when `failure` is set
  /// ContourOnRelief: a contour round the relief, or an open one, runs over relief labels for
  /// more than r. Either it crosses the relief or the classifier takes the background there for
  /// relief (spots too few or too small to describe its texture); the labels cannot tell which,
  /// and from relief labels all the way in the coarse snake would run across the relief.
  std::optional<Failure> failure;
};

/// Moves each initial contour to the relief boundary (paper 000 §4.3): the contour is snapped
/// and joined on the surface (snake/snake_curve.h); the coarse evolution uses the
/// classification energy E_f^c (eq. 14) with deflation, tension and bending, at the coarse
/// segment length; h is then estimated from the step across the coarse contours
/// (relief/relief_height.h, within 2 r) unless given; then finish_boundary
/// (relief/contour_optimisation.h). A closed contour moves into the side it encloses, or
/// outwards if it is a hole (relief/contour_region.h); an open one into the side where the
/// classification finds more relief. A contour in a hole that lies mostly on relief labels
/// (the classifier's halo fills narrow holes) skips the coarse phase: it has no edge of the
/// labels to move to. `labels` are the classification's, one 0/1 per vertex; r is
/// `options.texture_radius` (the classification's radius).
/// \throw InvalidInput for an unusable contour (snake/snake_curve.h), labels that are not one
///        0/1 per vertex, a negative segment length, as check_boundary_inputs, or a height that
///        cannot be estimated.
ClassifiedBoundary trace_classified_boundary(const SurfaceContext& at, std::span<const int> labels,
                                             std::span<const Curve> contours,
                                             const BoundaryOptions& options,
                                             const ClassifiedCoarseOptions& coarse = {});

}  // namespace reliefseg
