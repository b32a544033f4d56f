// The two snake phases on every synthetic scene, from its classification and its own rough
// contours, closed or open (label "slow").
#include <gtest/gtest.h>

#include <cstdio>

#include "reliefseg/eval/boundary_distance.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/relief/relief_boundary.h"
#include "reliefseg/relief/relief_classification.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {
namespace {

/// Ceilings of the final contour's distance to the truth in mean edge lengths (predicted to
/// truth mean and 95th percentile), 10-20% above what was measured (docs/snakes.md);
/// the target is a mean of 0.75 and a 95th percentile of 2.
struct Ceiling {
  const char* scene;
  double mean, p95;
  double kappa;  ///< floor of the region's kappa against the truth, 0.02 under the measured
};
constexpr Ceiling kCeilings[] = {
    {"bird-dimples", 0.8, 2.1, 0.92},      {"figure-pits", 0.95, 1.9, 0.94},
    {"men-two-textures", 1.35, 2.1, 0.90}, {"lady-weak-step", 1.1, 5.0, 0.88},
    {"letters-knurl", 1.25, 2.5, 0.91},    {"vase-bird", 6.6, 9.2, 0.62},
    {"band-grooves", 1.7, 2.4, 0.94},  // two open contours
};

TEST(ReliefBoundaryScenes, ClassificationApproachOnEveryScene) {
  for (const Ceiling& ceiling : kCeilings) {
    const ReliefScene scene = make_scene(find_scene(ceiling.scene));
    const ReliefClassification c =
        classify_relief(scene.mesh, resolve_spots(scene.mesh, scene.spots));
    const ReliefBoundary b = trace_relief_boundary(scene.mesh, c.labels, c.radius, scene.contours);
    std::vector<Curve> coarse, final;
    for (const SnakeCurve& s : b.coarse) coarse.push_back(to_curve(s));
    for (const SnakeCurve& s : b.final) final.push_back(to_curve(s));
    const double e = scene.mean_edge_length;
    const BoundaryDistance dc = boundary_distance(coarse, scene.boundary, 0.25 * e, e);
    const BoundaryDistance df = boundary_distance(final, scene.boundary, 0.25 * e, e);
    const std::vector<int> truth(scene.labels.begin(), scene.labels.end());
    const double kappa = score_labels(truth, contour_region(scene.mesh, b.final, b.sides)).kappa;
    std::printf(
        "%-18s h %.2f (true %.2f)  coarse %.2f/%.2f  final %.2f/%.2f (truth to final %.2f/%.2f) "
        " %.2f + %.2f s  region kappa %.3f (classification %.3f)\n",
        ceiling.scene, b.relief_height, scene.relief_height, dc.predicted_to_truth.mean,
        dc.predicted_to_truth.p95, df.predicted_to_truth.mean, df.predicted_to_truth.p95,
        df.truth_to_predicted.mean, df.truth_to_predicted.p95, b.coarse_seconds,
        b.optimisation_seconds, kappa, score_labels(truth, c.labels).kappa);
    EXPECT_GE(kappa, ceiling.kappa) << ceiling.scene;
    EXPECT_LE(df.predicted_to_truth.mean, ceiling.mean) << ceiling.scene;
    EXPECT_LE(df.predicted_to_truth.p95, ceiling.p95) << ceiling.scene;
    // Measured: -31% on the vase (the plane fitted to the background sags on its curved base,
    // and its coarse contours stop in the classifier's halo), -23% on band-grooves, 1-14% on
    // the other five.
    EXPECT_NEAR(b.relief_height, scene.relief_height, 0.35 * scene.relief_height) << ceiling.scene;
  }
}

}  // namespace
}  // namespace reliefseg
