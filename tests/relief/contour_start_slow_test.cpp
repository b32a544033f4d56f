// The start point and the direction of a closed contour (label "slow"): by either approach,
// every rotation of the user's point list and its reverse gives a good relief or a failure
// that says why, never a wrong relief with success.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "reliefseg/eval/label_scores.h"
#include "reliefseg/relief/classified_boundary.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {
namespace {

/// The contours with the first one's points rotated by k, and reversed if asked.
std::vector<Curve> started_at(std::vector<Curve> contours, std::size_t k, bool reversed) {
  std::vector<Vec3>& points = contours[0].points;
  std::rotate(points.begin(), points.begin() + std::ptrdiff_t(k % points.size()), points.end());
  if (reversed) std::reverse(points.begin(), points.end());
  return contours;
}

TEST(ContourStart, EveryStartAndDirectionGivesTheReliefOrSaysItFailed) {
  // bird-dimples: 32 points round the bird (and a contour in the hole under it). At the default
  // r, from 6 of the 64 starts and directions the smoothing approach's snake crosses the bird's
  // worn-down beak on the smoothed mesh and runs over the body (region kappa 0.36-0.39, 6.6-22%
  // of the final contours without a relief step beside them); its check of the step along the
  // final contours (BoundaryOptions::max_stepless, 3%) refuses those, and from 6 more its snake
  // does not settle. Measured: 52 starts give 0.959-0.981 at r, the retries with more
  // smoothing 11 more at 1.5 r (0.975-0.981) and the last at 2.25 r (0.945). The
  // classification approach gives 0.976-0.984 from every one.
  const ReliefScene scene = make_scene(find_scene("bird-dimples"));
  const std::vector<int> truth(scene.labels.begin(), scene.labels.end());
  const SpotVertices spots = resolve_spots(scene.mesh, scene.spots);
  const ReliefClassification classification = classify_relief(scene.mesh, spots);
  const SurfaceContext at(scene.mesh);
  const BoundaryOptions shared{.texture_radius = classification.radius};
  std::size_t smoothed = 0, refused = 0;
  double worst_classified = 1;
  for (const bool reversed : {false, true}) {
    for (std::size_t k = 0; k < scene.contours[0].points.size(); ++k) {
      SCOPED_TRACE(::testing::Message() << "start " << k << (reversed ? ", reversed" : ""));
      const std::vector<Curve> contours = started_at(scene.contours, k, reversed);
      const ReliefExtraction x =
          extract_relief(scene.mesh, std::nullopt, contours, {.method = ExtractionMethod::Smooth});
      if (x.failure) {
        ++refused;
      } else {
        ++smoothed;
        EXPECT_GE(score_labels(truth, x.labels).kappa, 0.94);
      }
      // The classification approach from the same labels, checked as extract_relief does.
      const ClassifiedBoundary traced =
          trace_classified_boundary(at, classification.labels, contours, shared);
      ASSERT_FALSE(traced.failure) << traced.failure->message;
      const ReliefBoundary& b = traced.boundary;
      const std::vector<int> region = contour_region(scene.mesh, b.final);
      const double kappa = score_labels(truth, region).kappa;
      EXPECT_GE(kappa, 0.95);
      EXPECT_FALSE(
          check_step_along(estimate_relief_step(at, b.final, region, 2 * classification.radius),
                           shared.max_stepless));
      worst_classified = std::min(worst_classified, kappa);
    }
  }
  std::printf(
      "smoothing: %zu of 64 starts give a relief, %zu fail their checks; "
      "classification: worst region kappa %.3f\n",
      smoothed, refused, worst_classified);
  EXPECT_GE(smoothed, 60u);  // measured 64
}

}  // namespace
}  // namespace reliefseg
