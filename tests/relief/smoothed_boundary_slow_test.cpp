// The smoothing approach on every synthetic scene, and the automatic choice on the weak step
// and on rough contours (label "slow").
#include <gtest/gtest.h>

#include <cstdio>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/mesh_builder.h"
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
    {"bird-dimples", 0.95, 0.5, 1.25},      {"men-two-textures", 0.95, 0.47, 0.9, 2},
    {"letters-knurl", 0.95, 0.67, 1.02, 2}, {"band-grooves", 0.97, 0.28, 0.66},
    {"vase-bird", 0.96, 0.3, 0.75},         {"figure-pits", 0.96, 0.37, 0.72},
};

std::vector<int> truth_of(const ReliefScene& scene) {
  return {scene.labels.begin(), scene.labels.end()};
}

TEST(SmoothedBoundaryScenes, SmoothingApproachOnEveryClearStep) {
  for (const Expected& expected : kClearSteps) {
    const ReliefScene scene = make_scene(find_scene(expected.scene));
    const ReliefExtraction x = extract_relief(scene.mesh, std::nullopt, scene.contours,
                                              {.method = ExtractionMethod::Smooth});
    ASSERT_FALSE(x.failure) << expected.scene << ": " << x.failure->message;
    std::vector<Curve> final;
    for (const Contour& s : x.boundary.final) final.push_back(to_curve(s.curve));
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
    for (std::size_t i = 0; i < x.boundary.optimisation_reports.size(); ++i) {
      EXPECT_TRUE(x.boundary.coarse_reports[i].converged) << expected.scene << " contour " << i;
      EXPECT_TRUE(x.boundary.optimisation_reports[i].converged)
          << expected.scene << " contour " << i;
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
  ASSERT_FALSE(x.failure) << x.failure->message;
  ASSERT_TRUE(x.smoothing.has_value());
  ASSERT_TRUE(x.smoothing->failure);
  std::printf("smooth: %s\n", x.smoothing->failure->message.c_str());
  EXPECT_EQ(x.method, ExtractionMethod::Classify);
  ASSERT_TRUE(x.fallback);
  EXPECT_EQ(x.fallback->reason, x.smoothing->failure->reason);
  EXPECT_EQ(x.fallback->message, x.smoothing->failure->message);
  const double kappa = score_labels(truth_of(scene), x.labels).kappa;
  std::printf("auto: kappa %.3f\n", kappa);
  EXPECT_GE(kappa, 0.95);  // the classification approach's floor (relief_classification_slow_test)
}

TEST(SmoothedBoundaryScenes, AutoOnARoughRectangleFarFromTheRelief) {
  // A user's rough contour: four points, 8 mm (2.3 r) beyond the bird's bounding box on the
  // plaque, so farther still from its concave parts; with the scene's contour in the hole.
  // Smoothing's snake, caught on its way by what is left of the dimples, pinches into strands
  // (docs/smoothing.md); Auto then classifies.
  const ReliefScene scene = make_scene(find_scene("bird-dimples"));
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (Vertex v : scene.mesh.vertices()) {
    if (scene.labels[v.idx()])
      lo = lo.cwiseMin(scene.mesh.position(v)), hi = hi.cwiseMax(scene.mesh.position(v));
  }
  const auto rectangle = [](double x0, double y0, double x1, double y1) {
    return Curve{.closed = true, .points = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}}};
  };
  const double m = 8;
  ASSERT_EQ(scene.hole_contours, 1u);
  const std::vector<Curve> rough{rectangle(lo.x() - m, lo.y() - m, hi.x() + m, hi.y() + m),
                                 scene.contours.back()};
  const SpotVertices spots = resolve_spots(scene.mesh, scene.spots);
  const ReliefExtraction x =
      extract_relief(scene.mesh, spots, rough, {.method = ExtractionMethod::Auto});
  ASSERT_FALSE(x.failure) << x.failure->message;
  std::vector<Curve> final;
  for (const Contour& c : x.boundary.final) final.push_back(to_curve(c.curve));
  const double e = scene.mean_edge_length;
  const BoundaryDistance d = boundary_distance(final, scene.boundary, 0.25 * e, e);
  const double kappa = score_labels(truth_of(scene), x.labels).kappa;
  std::printf("rough rectangle: %s (fallback: %s), final %.2f/%.2f, kappa %.3f\n",
              x.method == ExtractionMethod::Classify ? "classify" : "smooth",
              x.fallback ? x.fallback->message.c_str() : "", d.predicted_to_truth.mean,
              d.predicted_to_truth.p95, kappa);
  EXPECT_EQ(x.relief_components, 1u);
  EXPECT_GE(kappa, 0.95);  // the targets
  EXPECT_LE(d.predicted_to_truth.mean, 0.75);
  EXPECT_LE(d.predicted_to_truth.p95, 2);
  // A rectangle round the right half of the bird crosses its body and branch: no result, by
  // either approach (smoothing finds the region it bounds below the background beside it and
  // Auto classifies, which finds the contour on relief labels).
  const std::vector<Curve> across{rectangle(50, lo.y() - m, hi.x() + m, hi.y() + m)};
  for (ExtractionMethod method : {ExtractionMethod::Auto, ExtractionMethod::Classify}) {
    const ReliefExtraction refused = extract_relief(scene.mesh, spots, across, {.method = method});
    ASSERT_TRUE(refused.failure);
    EXPECT_EQ(refused.failure->reason, FailureReason::ContourOnRelief) << refused.failure->message;
  }
}

TEST(SmoothedBoundaryScenes, FacesOrientedInwardsGiveTheSameRelief) {
  // A scan's faces may point either way: with every face of bird-dimples reversed the relief
  // lies below the background along the normals, and each approach finds it on the other side
  // (smoothing failed with "no raised step", classification gave region kappa 0.80).
  const ReliefScene scene = make_scene(find_scene("bird-dimples"));
  const SurfaceMesh inwards = reverse_orientation(scene.mesh);
  const SpotVertices spots = resolve_spots(inwards, scene.spots);
  for (const ExtractionMethod method : {ExtractionMethod::Smooth, ExtractionMethod::Classify}) {
    const ReliefExtraction out =
        extract_relief(scene.mesh, spots, scene.contours, {.method = method});
    const ReliefExtraction in = extract_relief(inwards, spots, scene.contours, {.method = method});
    ASSERT_FALSE(in.failure) << in.failure->message;
    EXPECT_TRUE(in.against_normals);
    EXPECT_FALSE(out.against_normals);
    EXPECT_GE(score_labels(truth_of(scene), in.labels).kappa, 0.95);
    EXPECT_GE(score_labels(out.labels, in.labels).kappa, 0.99);  // the same relief either way
    // The cut is of the input: the relief's faces keep the input's orientation.
    EXPECT_LT(face_normal(in.cut.relief.mesh, Face(0)).z(), 0) << "inward faces stay inward";
  }
}

}  // namespace
}  // namespace reliefseg
