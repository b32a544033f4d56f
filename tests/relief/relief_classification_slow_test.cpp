// End-to-end classification on every synthetic scene and on the two scanned fragments (label
// "slow": run by `make test`, left out of the sanitizer run).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/eval/label_scores.h"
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
    std::vector<int> marked = keep_marked_regions(mesh, r.labels, spots.relief);
    cases.emplace_back(std::move(marked), std::move(r));
  }
  auto unfiltered = std::pair(cases[0].second.labels, cases[0].second);
  cases.push_back(std::move(unfiltered));
  return cases;
}

/// Ground-truth kappa floors per scene and case (sffs, all, kappa with the marked-region filter;
/// sffs without it), 0.03-0.05
/// under what the classifier reaches (docs/classification.md lists the measured values). The
/// errors lie in a band of width ~r along the boundary, where the balls mix both classes.
struct Floor {
  const char* scene;
  double kappa[4];
};
constexpr Floor kFloors[] = {
    {"bird-dimples", {0.85, 0.85, 0.87, 0.65}},   {"men-two-textures", {0.75, 0.84, 0.79, 0.75}},
    {"lady-weak-step", {0.78, 0.75, 0.33, 0.55}}, {"letters-knurl", {0.72, 0.89, 0.86, 0.72}},
    {"band-grooves", {0.83, 0.85, 0.87, 0.79}},   {"vase-bird", {0.65, 0.71, 0.69, 0.65}},
    {"figure-pits", {0.90, 0.92, 0.84, 0.72}},
};

TEST(ReliefClassificationScenes, EveryStrategyOnEveryScene) {
  for (const Floor& floor : kFloors) {
    const ReliefScene scene = make_scene(find_scene(floor.scene));
    const SpotVertices spots = resolve_spots(scene.mesh, scene.spots);
    const std::vector<int> truth(scene.labels.begin(), scene.labels.end());
    const auto cases = classify_every_case(scene.mesh, spots);
    for (int c = 0; c < 4; ++c) {
      const auto& [labels, r] = cases[std::size_t(c)];
      const LabelScores s = score_labels(truth, labels);
      std::printf("%-18s %-17s kappa %.3f IoU %.3f  (%zu features, cv kappa %.3f)\n", floor.scene,
                  kCaseNames[c], s.kappa, s.iou, r.features.size(), r.cv_kappa);
      EXPECT_GT(r.cv_kappa, 0.6) << floor.scene << " " << kCaseNames[c];
      EXPECT_GE(s.kappa, floor.kappa[c]) << floor.scene << " " << kCaseNames[c];
    }
  }
}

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
