#pragma once

#include <optional>
#include <span>
#include <vector>

#include "reliefseg/relief/contour_optimisation.h"
#include "reliefseg/relief/mesh_smoothing.h"
#include "reliefseg/relief/relief_height.h"

namespace reliefseg {

/// The smoothing approach's coarse phase (paper 000 §5) and its checks.
struct SmoothedCoarseOptions {
  /// r for this approach alone (its smoothing, segments, the step estimate and the contour
  /// optimisation); 0 = BoundaryOptions::texture_radius.
  double texture_radius = 0;
  SmoothingScheme scheme = SmoothingScheme::Laplacian;
  int smoothing_iterations = 0;  ///< 0 = default_smoothing_iterations(r, mean edge length)
  double coarse_segment = 0;     ///< segment length on the smoothed mesh; 0 = r / 2
  int refinements = 1;           ///< refinement phases: each halves the segment length
  /// On the smoothed mesh; the deflation is balanced against tension and bending
  /// (snake/energy_terms.h).
  SnakeWeights weights;
  double step = 10;          ///< the step energy E_f = -sign(P) P^2 on the smoothed mesh
  int max_iterations = 400;  ///< per phase and contour
  /// When a check fails, the approach runs again from the start with r, and so the smoothing,
  /// `retry_growth` times larger, up to `retries` times: the default r, 8 mean edges, is a
  /// smaller share of the texture on a finer scan of it. Only where neither
  /// BoundaryOptions::texture_radius nor the smoothing iterations are given.
  int retries = 2;
  double retry_growth = 1.5;
  double min_step_ratio = 1.5;    ///< fail unless h is at least this times the texture height
  double min_step_support = 0.5;  ///< fail unless this fraction of the contour lies on a step
  /// Its contours come to the foot from the smoothed mesh, not through a classifier's halo:
  /// the paper's reach h, and the wall move's halo rule off.
  CoarseSpread spread{.reach = 1, .halo = 0};
};

/// A run of the smoothing approach at one r that a check failed.
struct SmoothingAttempt {
  double radius = 0;
  int smoothing_iterations = 0;
  Failure failure;
};

/// The relief boundary found by the smoothing approach, or why it was not.
struct SmoothedBoundary {
  SurfaceMesh smoothed;  ///< the input, smoothed (same topology)
  double radius = 0;     ///< the r it used
  int smoothing_iterations = 0;
  std::vector<Contour> on_smoothed;  ///< the contours after the evolution on the smoothed mesh
  /// coarse: on_smoothed mapped back onto the input; the rest as finish_boundary leaves it
  /// (empty after a failed check before the optimisation); the coarse seconds include the
  /// smoothing and the evolution on the smoothed mesh.
  ReliefBoundary boundary;
  ReliefStep step;                 ///< across the final contours, on the input mesh
  double step_support = 0;         ///< fraction of the smoothed contours' snaxels on a concave step
  std::optional<Failure> failure;  ///< the first check that failed, if any
  double smoothing_seconds = 0;
  /// The runs at smaller r that failed before this one, or, when every run failed (this is
  /// then the first), the runs at larger r.
  std::vector<SmoothingAttempt> retries;
};

/// The smoothing approach to the relief boundary (paper 000 §3.2, §5), for raised reliefs:
/// 1. the mesh is smoothed (relief/mesh_smoothing.h) until the texture is gone;
/// 2. on the smoothed mesh, the authors' smooth-background snake (§2.5): each contour, snapped
///    and joined on the input, moves at the coarse segment length with tension, bending, a
///    deflation balanced against them, and the step energy -sign(P) P^2 on the smoothed mesh's
///    1-ring planarity P (eq. 1, normalised by its 99th percentile of |P|), whose well is the
///    concave foot of the smoothed step; then each refinement phase halves the segment length
///    (to no less than 2 mean edge lengths) and moves on, so that the snake explores
///    concavities narrower than a coarse segment;
/// 3. the snaxels keep their faces and barycentric coordinates on the input mesh (§5.3);
///    h is estimated from the step across them (relief/relief_height.h, within 2 r, the region
///    they bound taken as relief) unless given, and finish_boundary optimises them there
///    (relief/contour_optimisation.h) as for the classification approach.
/// A closed contour moves into what it encloses, or outwards if it is a hole
/// (relief/contour_region.h); an open one towards the side that rises (across it at r, 2 r,
/// 4 r and on, doubling, up to half the gap to the nearest other open contour).
/// Checks, the first to fail in `failure` (then the approach runs again with more smoothing,
/// SmoothedCoarseOptions::retries): the contours collapsed (their region holds no
/// vertex) or enclose the whole mesh; a phase on the smoothed mesh ran out of iterations
/// (nothing held the snake); fewer than min_step_support of the smoothed contours' snaxels lie
/// on a concave step (P at least a quarter of its 99th percentile): no step survived the
/// smoothing; no snaxel sees both sides; the region is not raised; the step across the final
/// contours is under min_step_ratio times the texture beside them; more than
/// BoundaryOptions::max_stepless of their length sees no relief step (check_step_along).
/// When every run fails, the result is the first run's, its failure's message naming the larger
/// r tried.
/// On the random family's training seeds 1-40 (reliefseg_accuracy) the retries turn 11 of the
/// 40 runs at 57k vertices from exit 4 into results (kappa 0.87-0.99; 22 of the 22 scenes whose
/// step is at least 1.5 times the texture depth, against 14) and one at 14k (0.935), and
/// change no other; docs/accuracy.md has the held-out figures.
/// \throw InvalidInput for an unusable contour (snake/snake_curve.h), a negative option, more
///        smoothing iterations than 2 (extent / mean edge)^2 (the mesh all one blur), or as
///        check_boundary_inputs.
SmoothedBoundary trace_smoothed_boundary(const SurfaceContext& at, std::span<const Curve> contours,
                                         const BoundaryOptions& options,
                                         const SmoothedCoarseOptions& coarse = {});

}  // namespace reliefseg
