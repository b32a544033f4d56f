#pragma once

#include <optional>
#include <span>

#include "reliefseg/relief/contour.h"

namespace reliefseg {

/// The step across contours lying near a relief's foot, and the background texture beside it.
struct ReliefStep {
  double height = 0;   ///< h: signed, negative for an engraving (model units)
  double texture = 0;  ///< the background's relief: 2nd to 98th percentile of its heights
  /// The fraction of the contours' length whose snaxels' own step is not a step of the
  /// relief: under half of h, or of h's opposite sign (where a contour crossed the relief, the
  /// region lies below the relief beside it).
  double weak = 0;
};

/// Estimates the relief height h from the step across contours lying near the relief's foot
/// (paper 000 §4.3.2 uses h for the segment length, the planarity ball and the attraction
/// reach), and the height of the background texture beside them (paper 000 §5: the smoothing
/// approach needs a step higher than the texture). Around each snaxel (at most 64 per snake,
/// evenly spread), the vertices within geodesic distance `radius` are split by their label; a
/// least-squares plane is fitted to the background ones (its normal oriented like their vertex
/// normals), the snaxel's step is the 90th or the 10th percentile of the relief vertices'
/// offsets from that plane, whichever lies farther from it (the top of a raised relief or
/// the bottom of an engraving, rather than its wall), and its texture the spread (98th minus
/// 2nd percentile) of the background vertices' heights over their least-squares quadric
/// height field (relief_detail.h), which, unlike the plane, takes a curved base's sagitta over
/// the ball out of them (on a vase at 14k vertices, balls of 14 mm, a texture 0.25 deep read
/// 2.13 over the plane, 0.24 over the quadric). Both are medians over the snaxels whose balls
/// hold at least 10 vertices of each class; `weak` weighs those whose step is not at least
/// h / 2 on h's side by the length of contour each stands for. On a curved base the plane's
/// sagitta biases the step; it stays over the plane because the quadric, fitted on the
/// background's side and extrapolated across the contour, made the classification approach's
/// step checks refuse right results (16 of the 19 results it changed on random seeds
/// 10001-10040). \throw InvalidInput if radius is not positive, there is not one 0/1 label per
/// vertex, or no snaxel sees both classes.
ReliefStep estimate_relief_step(const SurfaceContext& at, std::span<const Contour> contours,
                                std::span<const int> labels, double radius);

/// The check of BoundaryOptions::max_stepless on a step estimated across final contours:
/// a StepMissing failure, saying how much of the contours' length has no relief step across
/// it, when `step.weak` exceeds `max_stepless`.
std::optional<Failure> check_step_along(const ReliefStep& step, double max_stepless);

}  // namespace reliefseg
