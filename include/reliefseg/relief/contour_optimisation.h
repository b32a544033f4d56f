#pragma once

#include <span>
#include <vector>

#include "reliefseg/relief/contour.h"
#include "reliefseg/relief/relief_foot.h"
#include "reliefseg/relief/relief_wall.h"

namespace reliefseg {

/// Weights and extents of the contour optimisation (paper 000 §4.3.2, §5.3), the same for both
/// approaches.
struct ContourOptimisationOptions {
  /// Tension and bending; no deflation unless given (the paper's optimisation has none).
  SnakeWeights weights{.deflation = 0};
  double planarity = 1;   ///< E_f^o, eq. 15
  double attraction = 1;  ///< E_a, eq. 16
  /// Radius of the balls of the integral planarity P of E_f^o and E_a, in h (the paper: h),
  /// and never under 2 mean edge lengths. Over balls of radius h, P peaks up a wall narrower
  /// than h, inside the foot; at h/2 the final contours lie nearer the foot (docs/snakes.md).
  double ball = 0.5;
  int max_iterations = 400;
  /// Then the snaxels left at the foot of a texture bump move in to the relief's wall
  /// (relief/relief_wall.h), and the contours they belong to are optimised again, the
  /// attraction reaching `wall_reach` h.
  WallOptions wall;
  double wall_reach = 0.5;
};

/// How far from the relief's foot an approach's coarse contours may lie, which the
/// optimisation allows for: the approaches differ here, and only here.
struct CoarseSpread {
  /// How far across the curve E_a looks for the planarity peak, in h (eq. 16: within h).
  double reach = 1;
  /// The wall move's halo rule, in mean edge lengths (relief/relief_wall.h); 0 = off.
  double halo = 0;
};

/// What both approaches share (relief/relief_extraction.h owns it).
struct BoundaryOptions {
  double relief_height = 0;   ///< h, model units; 0 = estimated from the coarse contours
  double texture_radius = 0;  ///< r, model units; 0 = default_texture_radius
  ContourOptimisationOptions optimisation;
  FootOptions foot;  ///< the optimised contours then move out to the foot
  /// A relief stands on its contour's inner side all along it. The final contours fail when
  /// more than this fraction of their length sees no step of the relief across it (under
  /// h / 2 between the region and the background beside it, ReliefStep::weak): there the
  /// contour does not follow the relief's foot (a snake that ran over a thin part and across
  /// the relief's top, or one that cut a part off). Over the scenes, seeds and contour starts
  /// of docs/snakes.md, results of region kappa 0.93 or more had at most 2.7% of their length
  /// without it, those under 0.9 more than 4%.
  double max_stepless = 0.03;
};

/// Checks what both approaches take before either runs. \throw InvalidInput if there is no
/// contour, a contour fails check_curves (core/annotations.h), h or r is negative, or h or r
/// exceeds the mesh's extent (its bounding box's diagonal; such a value is a unit mistake, and
/// would make every ball the whole mesh).
void check_boundary_inputs(const SurfaceContext& at, std::span<const Curve> contours,
                           const BoundaryOptions& options);

/// A relief's boundary as both approaches find it: a coarse phase of the approach's own, then
/// the same optimisation, wall move and move to the foot (finish_boundary).
struct ReliefBoundary {
  /// After the coarse phase, one per contour, or more where a contour split at a pinch.
  std::vector<Contour> coarse;
  std::vector<Contour> optimised;  ///< after the contour optimisation
  WallMove wall;                   ///< its move onto the wall, between its two passes
  std::vector<Contour> final;      ///< the optimised contours moved out to the foot
  std::vector<EvolutionReport> coarse_reports;
  std::vector<EvolutionReport> optimisation_reports;  ///< both optimisation passes together
  double relief_height = 0;                           ///< h used (estimated or given), model units
  bool height_estimated = false;
  FootEstimate foot;  ///< how far the optimised contours moved out to the foot
  double coarse_seconds = 0, optimisation_seconds = 0;
};

/// The contours after the optimisation phase, with one report per contour.
struct OptimisedContours {
  std::vector<Contour> contours;
  std::vector<EvolutionReport> reports;  ///< both optimisations together
  WallMove wall;                         ///< the contours moved onto the wall, between them
};

/// Contour optimisation (paper 000 §4.3.2, and §5.3 for the smoothing approach): each contour,
/// lying near the relief's foot, is resampled to the mean edge length and evolved towards its
/// side with tension, bending, E_f^o = -sign(P) P^2 (eq. 15) on the integral planarity P over
/// geodesic balls of the options' radius (texture/texture_features.h, computed only within the
/// ball radius, the reach and a segment of the contours, normalised by its 99th percentile of
/// |P|) and the attraction E_a (eq. 16) reaching `spread.reach` h. Then move_onto_walls (with
/// `spread.halo`), and the contours with a moved snaxel are optimised again likewise with the
/// reach `wall_reach` h.
/// \throw InvalidInput if h, a reach or the ball radius is not positive, or as evolve_snake and
///        move_onto_walls.
OptimisedContours optimise_contours(const SurfaceContext& at, std::span<const Contour> contours,
                                    double relief_height, const CoarseSpread& spread,
                                    const ContourOptimisationOptions& options = {});

/// What both approaches do after their coarse phase: optimise_contours, estimate_foot and
/// move_across the estimated shift (relief/relief_foot.h). Returns the boundary with `coarse`,
/// `relief_height` and everything after them set.
/// \throw InvalidInput as those.
ReliefBoundary finish_boundary(const SurfaceContext& at, std::vector<Contour> coarse,
                               double relief_height, const CoarseSpread& spread,
                               const BoundaryOptions& options);

}  // namespace reliefseg
