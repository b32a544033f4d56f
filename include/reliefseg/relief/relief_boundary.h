#pragma once

#include <span>
#include <vector>

#include "reliefseg/relief/relief_foot.h"
#include "reliefseg/relief/relief_height.h"
#include "reliefseg/relief/relief_wall.h"
#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg {

/// Weights of the contour optimisation's energy terms (snake/energy_terms.h).
struct ContourOptimisationOptions {
  double tension = 1;
  double bending = 0.3;
  double planarity = 1;   ///< E_f^o, eq. 15
  double attraction = 1;  ///< E_a, eq. 16
  /// How far across the curve E_a looks for the planarity peak, in h (eq. 16: within h).
  double reach = 1;
  /// Radius of the balls of the integral planarity P of E_f^o and E_a, in h (the paper: h),
  /// and never under 2 mean edge lengths. Over balls of radius h, P peaks up a wall narrower
  /// than h, inside the foot; at h/2 the final contours lie nearer the foot on five of the
  /// seven scenes by the classification approach and on all six by smoothing (docs/snakes.md).
  double ball = 0.5;
  int max_iterations = 400;
  /// Then the snaxels left at the foot of a texture bump move in to the relief's wall
  /// (relief/relief_wall.h), and the contours they belong to are optimised again, the
  /// attraction reaching `wall_reach` h.
  WallOptions wall;
  double wall_reach = 0.5;
};

/// The contours after the optimisation phase, with one report per contour.
struct OptimisedContours {
  std::vector<SnakeCurve> curves;
  std::vector<EvolutionReport> reports;  ///< both optimisations together
  WallMove wall;                         ///< the contours moved onto the wall, between them
};

/// Contour optimisation (paper 000 §4.3.2, and §5.3 for the smoothing approach): each snake,
/// lying near the relief's foot, is resampled to the mean edge length and evolved towards
/// `sides[k]` with tension, bending, E_f^o = -sign(P) P^2 (eq. 15) on the integral planarity P
/// over geodesic balls of the options' radius (texture/texture_features.h, computed only
/// within the ball radius, the reach and a segment of the snakes, normalised by its 99th
/// percentile of |P|) and the attraction E_a (eq. 16) with the options' reach; no deflation.
/// Then move_onto_walls, and the contours with a moved snaxel are optimised again likewise with
/// the reach `wall_reach` h.
/// \throw InvalidInput if h, the reach or the ball radius is not positive, or as evolve_snake
///        and move_onto_walls.
OptimisedContours optimise_contours(const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                                    const VertexData<Vec3>& normals,
                                    const std::vector<SnakeCurve>& snakes,
                                    std::span<const SnakeSide> sides, double relief_height,
                                    const ContourOptimisationOptions& options = {});

struct ReliefBoundaryOptions {
  double relief_height = 0;   ///< h, model units; 0 = estimated from the coarse contours
  double coarse_segment = 0;  ///< coarse segment length; 0 = 0.9 h if h is given, else r / 2
  double tension = 1;         ///< coarse weights of the energy terms (snake/energy_terms.h)
  double bending = 0.3;
  double deflation = 1;
  double classification = 3;  ///< eq. 14
  int max_iterations = 400;   ///< coarse phase, per contour
  /// A closed coarse contour that pinched itself between two reliefs within this many coarse
  /// segments is split there (snake/pinch_split.h) and its parts evolve on; 0 = never split.
  double pinch_gap = 0.75;
  /// Reach 2 h, not the paper's h: the coarse contour stops where the labels change, and the
  /// classifier's boundary lies up to r/2 or more off the foot (docs/classification.md; the
  /// figures are in docs/snakes.md).
  ContourOptimisationOptions optimisation{.reach = 2};
  /// The optimised contours then move out to the wall's foot (relief/relief_foot.h).
  FootOptions foot;
};

/// The relief boundary found by the two snake phases of the classification approach (or, for
/// the smoothing approach, its coarse contours mapped back and optimised).
struct ReliefBoundary {
  /// After the coarse evolution, one per contour, or more where a contour split at a pinch.
  std::vector<SnakeCurve> coarse;
  std::vector<SnakeCurve> optimised;  ///< after the contour optimisation
  WallMove wall;                      ///< its move onto the wall, between its two passes
  std::vector<SnakeCurve> final;      ///< the optimised contours moved out to the foot
  std::vector<SnakeSide> sides;       ///< the side each snake moved into
  std::vector<EvolutionReport> coarse_reports, final_reports;
  double relief_height = 0;  ///< h used (estimated or given), model units
  bool height_estimated = false;
  FootEstimate foot;  ///< how far the optimised contours moved out to the foot
  double coarse_seconds = 0, optimisation_seconds = 0;
};

/// Moves each initial contour to the relief boundary (paper 000 §4.3): the contour is snapped
/// and joined on the surface (snake/snake_curve.h); the coarse evolution uses the
/// classification energy E_f^c (eq. 14) with deflation, tension and bending, at the coarse
/// segment length; h is then estimated from the step across the coarse contours
/// (relief/relief_height.h, within 2 r) unless given; then optimise_contours, and the move to the
/// foot. A closed contour moves into the side it encloses, or outwards if it is a hole
/// (relief/contour_region.h); an open one into the side where the classification finds more relief.
/// A contour in a hole that lies mostly on relief labels (the classifier's halo fills narrow holes)
/// skips the coarse phase: it has no edge of the labels to move to. Vertex normals are angle
/// weighted. \throw InvalidInput for an unusable contour (snake/snake_curve.h), a contour round the
///        relief or an open one that runs over relief labels for more than the texture radius
///        (it crosses the relief), labels that are not one 0/1 per vertex, a non-positive
///        texture radius, or a height that cannot be estimated.
ReliefBoundary trace_relief_boundary(const SurfaceMesh& mesh, std::span<const int> labels,
                                     double texture_radius, const std::vector<Curve>& contours,
                                     const ReliefBoundaryOptions& options = {});

}  // namespace reliefseg
