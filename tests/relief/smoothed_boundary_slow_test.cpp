// The smoothing approach on every synthetic scene, and the automatic choice on the weak step
// (label "slow").
#include <gtest/gtest.h>

#include <cstdio>

#include "reliefseg/eval/boundary_distance.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {
namespace {

/// Floors of the region's kappa (0.02 under the measured, docs/smoothing.md) and ceilings of the
/// final contour's distance to the truth in mean edge lengths (mean and 95th percentile, about
/// 15% over the measured), and the targets: a kappa of 0.95 and a mean of 0.75. `parts`:
/// the relief's connected parts in the truth (men-two-textures: two figures, each in its own
/// contour; letters-knurl: two letters inside one contour).
struct Expected {
  const char* scene;
  double kappa, mean, p95;
  std::size_t parts = 1;
};
constexpr Expected kClearSteps[] = {
    {"bird-dimples", 0.95, 0.5, 1.25},      {"men-two-textures", 0.94, 0.56, 1.2, 2},
    {"letters-knurl", 0.95, 0.67, 1.02, 2}, {"band-grooves", 0.96, 0.59, 0.99},
    {"vase-bird", 0.95, 0.44, 0.83},        {"figure-pits", 0.96, 0.44, 0.81},
};

std::vector<int> truth_of(const ReliefScene& scene) {
  return {scene.labels.begin(), scene.labels.end()};
}

TEST(SmoothedBoundaryScenes, SmoothingApproachOnEveryClearStep) {
  for (const Expected& expected : kClearSteps) {
    const ReliefScene scene = make_scene(find_scene(expected.scene));
    const ReliefExtraction x = extract_relief(scene.mesh, std::nullopt, scene.contours,
                                              {.method = ExtractionMethod::Smooth});
    ASSERT_TRUE(x.failure.empty()) << expected.scene << ": " << x.failure;
    std::vector<Curve> final;
    for (const SnakeCurve& s : x.boundary.final) final.push_back(to_curve(s));
    const double e = scene.mean_edge_length;
    const BoundaryDistance d = boundary_distance(final, scene.boundary, 0.25 * e, e);
    const double kappa = score_labels(truth_of(scene), x.labels).kappa;
    const SmoothedBoundary& s = *x.smoothing;
    std::printf(
        "%-18s %d iterations, step %.2f (true %.2f) over texture %.2f, support %.2f  final "
        "%.2f/%.2f (truth to final %.2f/%.2f)  %.2f + %.2f + %.2f s  kappa %.3f\n",
        expected.scene, s.smoothing_iterations, s.step.height, scene.relief_height, s.step.texture,
        s.step_support, d.predicted_to_truth.mean, d.predicted_to_truth.p95,
        d.truth_to_predicted.mean, d.truth_to_predicted.p95, s.smoothing_seconds,
        x.boundary.coarse_seconds - s.smoothing_seconds, x.boundary.optimisation_seconds, kappa);
    // As many parts as the truth (bird-dimples: the contour in the hole under the bird's legs
    // bounds none of its own), and every evolution converged.
    EXPECT_EQ(x.relief_components, expected.parts) << expected.scene;
    for (std::size_t i = 0; i < x.boundary.final_reports.size(); ++i) {
      EXPECT_TRUE(x.boundary.coarse_reports[i].converged) << expected.scene << " contour " << i;
      EXPECT_TRUE(x.boundary.final_reports[i].converged) << expected.scene << " contour " << i;
    }
    EXPECT_GE(kappa, expected.kappa) << expected.scene;
    EXPECT_GE(kappa, 0.95) << expected.scene;  // the targets
    EXPECT_LE(d.predicted_to_truth.mean, 0.75) << expected.scene;
    EXPECT_LE(d.predicted_to_truth.mean, expected.mean) << expected.scene;
    EXPECT_LE(d.predicted_to_truth.p95, expected.p95) << expected.scene;
    // Measured: +15% on letters-knurl (the plane fitted across the cylinder's curve), +8% on
    // band-grooves, within 5% on the others.
    EXPECT_NEAR(x.boundary.relief_height, scene.relief_height, 0.2 * scene.relief_height)
        << expected.scene;
  }
}

TEST(SmoothedBoundaryScenes, TheWeakStepFailsBySmoothingAndAutoFallsBackOnClassification) {
  const ReliefScene scene = make_scene(find_scene("lady-weak-step"));
  const ReliefExtraction x = extract_relief(scene.mesh, resolve_spots(scene.mesh, scene.spots),
                                            scene.contours, {.method = ExtractionMethod::Auto});
  ASSERT_TRUE(x.failure.empty()) << x.failure;
  ASSERT_TRUE(x.smoothing.has_value());
  std::printf("smooth: %s\n", x.smoothing->failure.c_str());
  EXPECT_FALSE(x.smoothing->failure.empty());
  EXPECT_EQ(x.method, ExtractionMethod::Classify);
  EXPECT_EQ(x.fallback, x.smoothing->failure);
  const double kappa = score_labels(truth_of(scene), x.labels).kappa;
  std::printf("auto: kappa %.3f\n", kappa);
  EXPECT_GE(kappa, 0.95);  // the classification approach's floor (relief_classification_slow_test)
}

}  // namespace
}  // namespace reliefseg
