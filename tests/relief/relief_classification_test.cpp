#include "reliefseg/relief/relief_classification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "reliefseg/core/errors.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/relief/feature_kappa_table.h"
#include "reliefseg/relief/marked_regions.h"
#include "reliefseg/synth/primitives.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {
namespace {

struct SmallScene {
  ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 8000});
  SpotVertices spots = resolve_spots(scene.mesh, scene.spots);
  std::vector<int> truth{scene.labels.begin(), scene.labels.end()};
};

const SmallScene& small_scene() {
  static const SmallScene scene;
  return scene;
}

TEST(ReliefClassification, SffsClassifiesASceneAndReportsItsTrainingErrors) {
  const SmallScene& s = small_scene();
  const ReliefClassification r =
      classify_relief(s.scene.mesh, s.spots, {.regions = RegionFilter::None});
  ASSERT_EQ(r.labels.size(), s.scene.mesh.n_vertices());
  ASSERT_EQ(r.decision_values.size(), Eigen::Index(r.labels.size()));
  for (std::size_t i = 0; i < r.labels.size(); ++i) {
    ASSERT_EQ(r.labels[i], r.decision_values(Eigen::Index(i)) > 0 ? 1 : 0);
  }
  EXPECT_FALSE(r.features.empty());
  EXPECT_LE(r.features.size(), 6u);
  EXPECT_EQ(r.selection_trace.empty(), false);
  EXPECT_GT(r.training_kappa, 0.95);
  EXPECT_GT(r.cv_kappa, 0.9);
  EXPECT_EQ(r.training_confusion.total(), r.relief_samples + r.background_samples);
  EXPECT_EQ(r.outliers.size(),
            r.training_confusion.false_relief + r.training_confusion.false_background);
  EXPECT_LE(r.search_samples, ClassificationOptions{}.search_samples);
  EXPECT_DOUBLE_EQ(r.svm.gamma, 1.0 / double(r.features.size()));
  EXPECT_GT(score_labels(s.truth, r.labels).kappa, 0.6);
  // Reproducible for a seed.
  const ReliefClassification again =
      classify_relief(s.scene.mesh, s.spots, {.regions = RegionFilter::None});
  EXPECT_EQ(again.labels, r.labels);
  EXPECT_EQ(again.features, r.features);
}

TEST(ReliefClassification, TrainsOnAStratifiedSampleOfLargeSpots) {
  const SmallScene& s = small_scene();
  const ReliefClassification whole =
      classify_relief(s.scene.mesh, s.spots, {.regions = RegionFilter::None});
  EXPECT_EQ(whole.spot_vertices, whole.relief_samples + whole.background_samples);
  const std::size_t cap = whole.spot_vertices / 3;
  const ReliefClassification sampled = classify_relief(
      s.scene.mesh, s.spots, {.regions = RegionFilter::None, .max_training_samples = cap});
  EXPECT_EQ(sampled.spot_vertices, whole.spot_vertices);
  const std::size_t used = sampled.relief_samples + sampled.background_samples;
  EXPECT_LE(used, cap + 1);
  EXPECT_GE(used, cap - 1);
  // Each class in its share (at least a tenth of the cap).
  const double share = double(whole.relief_samples) / double(whole.spot_vertices);
  EXPECT_NEAR(double(sampled.relief_samples) / double(used), std::max(share, 0.1), 0.01);
  EXPECT_EQ(sampled.training_confusion.total(), used);
  EXPECT_GT(score_labels(s.truth, sampled.labels).kappa,
            score_labels(s.truth, whole.labels).kappa - 0.05);
  // A class far smaller than its share of the cap keeps at least a tenth of it.
  SpotVertices few = s.spots;
  few.relief.resize(40);
  const ReliefClassification small_class = classify_relief(
      s.scene.mesh, few, {.regions = RegionFilter::None, .max_training_samples = 100});
  EXPECT_GE(small_class.relief_samples, 10u);
  EXPECT_THROW(classify_relief(s.scene.mesh, s.spots, {.max_training_samples = 5}), InvalidInput);
}

TEST(ReliefClassification, EachStrategyUsesItsFeatures) {
  const SmallScene& s = small_scene();
  const ReliefClassification all =
      classify_relief(s.scene.mesh, s.spots, {.strategy = FeatureStrategy::All});
  EXPECT_EQ(all.features, all_features());
  EXPECT_GT(all.training_kappa, 0.95);
  const ReliefClassification kappa =
      classify_relief(s.scene.mesh, s.spots, {.strategy = FeatureStrategy::Kappa});
  ASSERT_EQ(kappa.feature_kappas.size(), std::size_t(kFeatureCount));
  for (const FeatureId& id : kappa.features) {
    EXPECT_GT(kappa.feature_kappas[std::size_t(id.index())], 0.75) << id.name();
  }
  EXPECT_EQ(kappa.features.size(),
            std::size_t(std::count_if(kappa.feature_kappas.begin(), kappa.feature_kappas.end(),
                                      [](double k) { return k > 0.75; })));
}

TEST(ReliefClassification, GridSearchTunesTheSelectedFeaturesOnTheGrid) {
  const SmallScene& s = small_scene();
  const ReliefClassification defaults = classify_relief(s.scene.mesh, s.spots);
  const ReliefClassification searched =
      classify_relief(s.scene.mesh, s.spots, {.tuning = SvmTuning::GridSearch});
  EXPECT_EQ(searched.features, defaults.features);  // the search follows the selection
  const double log2_c = std::log2(searched.svm.c), log2_gamma = std::log2(searched.svm.gamma);
  EXPECT_EQ(log2_c, std::round(log2_c));
  EXPECT_EQ(log2_gamma, std::round(log2_gamma));
  EXPECT_GE(log2_c, -3);
  EXPECT_LE(log2_c, 11);
  EXPECT_GT(searched.cv_kappa, 0.9);
}

TEST(ReliefClassification, MarkedRegionsOnlyRemoveRelief) {
  const SmallScene& s = small_scene();
  const ReliefClassification raw =
      classify_relief(s.scene.mesh, s.spots, {.regions = RegionFilter::None});
  const ReliefClassification marked = classify_relief(s.scene.mesh, s.spots);
  for (std::size_t i = 0; i < raw.labels.size(); ++i) ASSERT_LE(marked.labels[i], raw.labels[i]);
  for (Vertex v : s.spots.relief) EXPECT_EQ(marked.labels[v.idx()], raw.labels[v.idx()]);
  // The filter is the last stage (the slow tests filter one unfiltered run themselves).
  EXPECT_EQ(marked.labels, keep_marked_regions(s.scene.mesh, raw.labels, s.spots.relief,
                                               ClassificationOptions{}.region_gap * raw.radius));
}

TEST(ReliefClassification, KappaTableRanksTheFeatureSffsPicksFirst) {
  const SmallScene& s = small_scene();
  const FeatureKappaTable table = feature_kappa_table(s.scene.mesh, s.spots);
  ASSERT_EQ(table.cv_kappa.size(), std::size_t(kFeatureCount));
  ASSERT_EQ(table.training_kappa.size(), std::size_t(kFeatureCount));
  for (int j = 0; j < kFeatureCount; ++j) {
    EXPECT_GE(table.cv_kappa[std::size_t(j)], -1.0);
    EXPECT_LE(table.cv_kappa[std::size_t(j)], 1.0);
  }
  const ReliefClassification r = classify_relief(s.scene.mesh, s.spots);
  const auto best = std::max_element(table.cv_kappa.begin(), table.cv_kappa.end());
  EXPECT_EQ(r.selection_trace.front().column, best - table.cv_kappa.begin());
  EXPECT_DOUBLE_EQ(r.selection_trace.front().kappa, *best);
}

TEST(ReliefClassification, RefusesUnusableSpots) {
  const SmallScene& s = small_scene();
  SpotVertices overlap = s.spots;
  overlap.background.push_back(s.spots.relief.front());
  EXPECT_THROW(classify_relief(s.scene.mesh, overlap), InvalidInput);
  SpotVertices few = s.spots;
  few.relief.resize(kMinClassVertices - 1);
  EXPECT_THROW(classify_relief(s.scene.mesh, few), InvalidInput);
  EXPECT_THROW(feature_kappa_table(s.scene.mesh, few), InvalidInput);
  EXPECT_THROW(
      classify_relief(s.scene.mesh, s.spots, {.regions = RegionFilter::None, .region_gap = -1}),
      InvalidInput);
  // A noise-free plane: the integral planarity is 0 at every vertex.
  const SurfaceMesh plane = make_plane({.nx = 40, .ny = 40});
  SpotVertices flat;
  for (Index i = 0; i < 40; ++i) flat.relief.push_back(Vertex(i + 41 * 20));
  for (Index i = 0; i < 40; ++i) flat.background.push_back(Vertex(i + 41 * 5));
  try {
    classify_relief(plane, flat);
    FAIL() << "a constant feature was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("F_11"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace reliefseg
