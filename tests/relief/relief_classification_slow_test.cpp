// The classification approach end to end (label "slow": run by `make test`, not built by the
// sanitizer run): the classifier by every strategy on every synthetic scene and on the two
// scanned fragments, and both snake phases from its labels on every scene, closed contours or
// open, from each scene's own rough contours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/eval/boundary_distance.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/relief/classified_boundary.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/relief/marked_regions.h"
#include "reliefseg/relief/relief_classification.h"
#include "reliefseg/synth/relief_scene.h"
#include "test_support.h"

namespace reliefseg {
namespace {

/// The four cases: sffs, all and kappa with the marked-region filter, and sffs without it (the
/// labels of the one sffs run, unfiltered and filtered: the filter is
/// relief/marked_regions.h, which classify_relief applies last).
constexpr FeatureStrategy kStrategies[] = {FeatureStrategy::Sffs, FeatureStrategy::All,
                                           FeatureStrategy::Kappa};
constexpr const char* kCaseNames[] = {"sffs", "all", "kappa", "sffs, all regions"};

/// Per case (kCaseNames), the classification's labels and the run they come from.
std::vector<std::pair<std::vector<int>, ReliefClassification>> classify_every_case(
    const SurfaceMesh& mesh, const SpotVertices& spots) {
  std::vector<std::pair<std::vector<int>, ReliefClassification>> cases;
  for (FeatureStrategy strategy : kStrategies) {
    ReliefClassification r =
        classify_relief(mesh, spots, {.strategy = strategy, .regions = RegionFilter::None});
    std::vector<int> marked = keep_marked_regions(mesh, r.labels, spots.relief,
                                                  ClassificationOptions{}.region_gap * r.radius);
    cases.emplace_back(std::move(marked), std::move(r));
  }
  auto unfiltered = std::pair(cases[0].second.labels, cases[0].second);
  cases.push_back(std::move(unfiltered));
  return cases;
}

/// Per scene: ground-truth kappa floors of the classification per case (sffs, all, kappa with
/// the marked-region filter; sffs without it), 0.03-0.05 under what the classifier reaches
/// (docs/classification.md lists the measured values; the errors lie in a band of width ~r
/// along the boundary, where the balls mix both classes). Then, for both snake phases from the
/// sffs classification: ceilings of the final contour's distance to the truth in mean edge
/// lengths (predicted to truth mean and 95th percentile), 10-20% above what was measured
/// (docs/snakes.md; the target is a mean of 0.75 and a 95th percentile of 2), and a
/// floor of the region's kappa against the truth, 0.02 under the measured.
struct Expected {
  double kappa[4];
  double mean, p95, region_kappa;
};
const std::map<std::string, Expected> kScenes = {
    // All seven meet the targets: their region floor is its 0.95.
    {"bird-dimples", {{0.85, 0.85, 0.87, 0.65}, 0.3, 0.67, 0.95}},
    {"lady-weak-step", {{0.81, 0.78, 0.33, 0.55}, 0.47, 1.45, 0.95}},
    {"band-grooves", {{0.83, 0.85, 0.87, 0.79}, 0.36, 0.74, 0.95}},  // two open contours
    {"figure-pits", {{0.90, 0.92, 0.84, 0.72}, 0.42, 0.75, 0.95}},
    {"men-two-textures", {{0.75, 0.84, 0.79, 0.75}, 0.5, 1.0, 0.95}},
    {"letters-knurl", {{0.72, 0.89, 0.86, 0.72}, 0.39, 0.8, 0.95}},  // split between its letters
    // Its optimised contour wraps the bumps beside the bird until moved onto the wall.
    {"vase-bird", {{0.65, 0.71, 0.69, 0.65}, 0.55, 1.3, 0.95}},
};

class ClassificationApproach : public ::testing::TestWithParam<std::string> {};

TEST_P(ClassificationApproach, EveryStrategyThenBothSnakePhases) {
  const Expected& expected = kScenes.at(GetParam());
  const char* name = GetParam().c_str();
  const ReliefScene scene = make_scene(find_scene(GetParam()));
  const SpotVertices spots = resolve_spots(scene.mesh, scene.spots);
  const std::vector<int> truth(scene.labels.begin(), scene.labels.end());
  const auto cases = classify_every_case(scene.mesh, spots);
  for (int c = 0; c < 4; ++c) {
    const auto& [labels, r] = cases[std::size_t(c)];
    const LabelScores s = score_labels(truth, labels);
    std::printf("%-18s %-17s kappa %.3f IoU %.3f  (%zu features, cv kappa %.3f)\n", name,
                kCaseNames[c], s.kappa, s.iou, r.features.size(), r.cv_kappa);
    EXPECT_GT(r.cv_kappa, 0.6) << kCaseNames[c];
    EXPECT_GE(s.kappa, expected.kappa[c]) << kCaseNames[c];
  }
  // The snakes move on the labels of sffs with the marked-region filter, classify_relief's
  // defaults.
  const auto& [labels, c] = cases[0];
  const ClassifiedBoundary traced = trace_classified_boundary(
      SurfaceContext(scene.mesh), labels, scene.contours, {.texture_radius = c.radius});
  ASSERT_FALSE(traced.failure) << traced.failure->message;
  const ReliefBoundary& b = traced.boundary;
  std::vector<Curve> coarse, final;
  for (const Contour& s : b.coarse) coarse.push_back(to_curve(s.curve));
  for (const Contour& s : b.final) final.push_back(to_curve(s.curve));
  const double e = scene.mean_edge_length;
  const BoundaryDistance dc = boundary_distance(coarse, scene.boundary, 0.25 * e, e);
  const BoundaryDistance df = boundary_distance(final, scene.boundary, 0.25 * e, e);
  const double kappa = score_labels(truth, contour_region(scene.mesh, b.final)).kappa;
  std::printf(
      "%-18s h %.2f (true %.2f)  coarse %.2f/%.2f  final %.2f/%.2f (truth to final %.2f/%.2f) "
      " %.2f + %.2f s  region kappa %.3f\n",
      name, b.relief_height, scene.relief_height, dc.predicted_to_truth.mean,
      dc.predicted_to_truth.p95, df.predicted_to_truth.mean, df.predicted_to_truth.p95,
      df.truth_to_predicted.mean, df.truth_to_predicted.p95, b.coarse_seconds,
      b.optimisation_seconds, kappa);
  EXPECT_GE(kappa, expected.region_kappa);
  EXPECT_LE(df.predicted_to_truth.mean, expected.mean);
  EXPECT_LE(df.predicted_to_truth.p95, expected.p95);
  // Measured: -28% on the vase (the plane fitted to the background sags on its curved base,
  // and its coarse contours stop in the classifier's halo), -23% on band-grooves, 1-14% on
  // the other five.
  EXPECT_NEAR(b.relief_height, scene.relief_height, 0.35 * scene.relief_height);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ClassificationApproach, ::testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const auto& [name, expected] : kScenes) names.push_back(name);
                           return names;
                         }()),
                         test::scene_test_name);

/// Spots drawn from labels: `count` centres per class, each at least 2 spot radii inside its
/// class (graph distance from the other class), spread by farthest-point sampling from a
/// seeded random start.
SpotVertices spots_from_labels(const SurfaceMesh& mesh, const std::vector<int>& labels,
                               double radius, int count) {
  std::vector<Vertex> border;
  for (Vertex v : mesh.vertices()) {
    for (Halfedge h : mesh.outgoing_halfedges(v)) {
      if (labels[mesh.to_vertex(h).idx()] != labels[v.idx()]) {
        border.push_back(v);
        break;
      }
    }
  }
  BoundedDijkstra dijkstra(mesh);
  std::vector<double> inside(mesh.n_vertices(), 0);
  for (const Reached& r : dijkstra.run(border)) inside[r.vertex.idx()] = r.distance;
  std::mt19937 random(7);
  TrainingSpots spots;
  for (int label : {1, 0}) {
    std::vector<Vertex> candidates;
    for (Vertex v : mesh.vertices()) {
      if (labels[v.idx()] == label && inside[v.idx()] > 2 * radius) candidates.push_back(v);
    }
    EXPECT_FALSE(candidates.empty());
    if (candidates.empty()) continue;
    std::vector<double> nearest(candidates.size(), 1e300);
    std::size_t pick = std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(random);
    for (int k = 0; k < count; ++k) {
      const Vertex centre = candidates[pick];
      (label ? spots.relief : spots.background)
          .push_back({.vertex = centre.idx(), .radius = radius});
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        nearest[i] =
            std::min(nearest[i], (mesh.position(candidates[i]) - mesh.position(centre)).norm());
      }
      pick = std::size_t(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    }
  }
  return resolve_spots(mesh, spots);
}

TEST(ReliefClassificationScans, ShrecFragmentsPerFaceIou) {
  struct Fragment {
    const char* name;
    double iou_floor[4];  // per case, 0.03-0.04 under the measured IoU
  };
  for (const Fragment& fragment : {Fragment{"face", {0.90, 0.84, 0.84, 0.85}},
                                   Fragment{"Eyebrow", {0.77, 0.76, 0.83, 0.70}}}) {
    const auto dir = test::data_dir() / "shrec18-dev";
    const BuiltMesh built = read_mesh(dir / (std::string(fragment.name) + ".off"));
    const SurfaceMesh& mesh = built.mesh;
    const std::vector<int> face_labels = read_labels(dir / (std::string(fragment.name) + ".seg"));
    ASSERT_EQ(face_labels.size(), mesh.n_faces());
    // A vertex is pattern ('relief') when most of its faces are.
    std::vector<int> votes(mesh.n_vertices(), 0), faces(mesh.n_vertices(), 0),
        labels(mesh.n_vertices());
    for (Face f : mesh.faces()) {
      for (Vertex v : mesh.face_vertices(f)) {
        ++faces[v.idx()];
        votes[v.idx()] += face_labels[f.idx()] != 0;
      }
    }
    for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = 2 * votes[i] > faces[i];
    const double h = mean_edge_length(mesh);
    const SpotVertices spots = spots_from_labels(mesh, labels, 5 * h, 8);
    const auto cases = classify_every_case(mesh, spots);
    for (int k = 0; k < 4; ++k) {
      const auto& [vertex_labels, r] = cases[std::size_t(k)];
      std::vector<int> truth, predicted;
      for (Face f : mesh.faces()) {
        int relief = 0;
        for (Vertex v : mesh.face_vertices(f)) relief += vertex_labels[v.idx()];
        truth.push_back(face_labels[f.idx()] != 0);
        predicted.push_back(relief >= 2);
      }
      const LabelScores s = score_labels(truth, predicted);
      std::printf(
          "%-8s %-17s per-face IoU %.3f kappa %.3f (%zu + %zu training vertices, %zu features)\n",
          fragment.name, kCaseNames[k], s.iou, s.kappa, r.relief_samples, r.background_samples,
          r.features.size());
      EXPECT_GE(s.iou, fragment.iou_floor[k]) << fragment.name << " " << kCaseNames[k];
    }
  }
}

}  // namespace
}  // namespace reliefseg
