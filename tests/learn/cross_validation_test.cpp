#include "reliefseg/learn/cross_validation.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <limits>

#include "learn/learn_fixtures.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {
namespace {

TEST(CrossValidation, FoldsAreStratifiedAndSeeded) {
  std::vector<int> labels(100, 0);
  std::fill(labels.begin(), labels.begin() + 30, 1);
  const std::vector<int> folds = stratified_folds(labels, 5, 7);
  for (int f = 0; f < 5; ++f) {
    int relief = 0, background = 0;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (folds[i] == f) (labels[i] ? relief : background) += 1;
    }
    EXPECT_EQ(relief, 6) << f;
    EXPECT_EQ(background, 14) << f;
  }
  EXPECT_EQ(stratified_folds(labels, 5, 7), folds);
  EXPECT_NE(stratified_folds(labels, 5, 8), folds);
  EXPECT_THROW(stratified_folds(labels, 1, 7), InvalidInput);
  EXPECT_THROW(stratified_folds(std::vector<int>{0, 0, 0, 1}, 2, 7), InvalidInput);
}

TEST(CrossValidation, SubsetKeepsTheClassProportions) {
  std::vector<int> labels(10000, 0);
  std::fill(labels.begin(), labels.begin() + 2000, 1);
  const std::vector<Eigen::Index> subset = stratified_subset(labels, 1000, 3);
  ASSERT_EQ(subset.size(), 1000u);
  EXPECT_TRUE(std::is_sorted(subset.begin(), subset.end()));
  EXPECT_EQ(std::adjacent_find(subset.begin(), subset.end()), subset.end());
  EXPECT_EQ(std::count_if(subset.begin(), subset.end(),
                          [&](Eigen::Index i) { return labels[std::size_t(i)] == 1; }),
            200);
  EXPECT_EQ(stratified_subset(labels, 1000, 3), subset);
  EXPECT_EQ(stratified_subset(labels, 20000, 3).size(), labels.size());
}

TEST(CrossValidation, SeparatesInformativeFromNoiseColumns) {
  const test::PlantedData data = test::planted_circle(500, 2, 5);
  const std::vector<int> folds = stratified_folds(data.labels, 5, 1);
  const std::vector<SvmCandidate> candidates = {
      {{0, 1}, {.c = 100}}, {{2, 3}, {.c = 100}}, {{0, 1, 2, 3}, {.c = 100}}};
  const std::vector<ConfusionMatrix> cv = cross_validate(data.x, data.labels, folds, candidates);
  ASSERT_EQ(cv.size(), 3u);
  for (const ConfusionMatrix& c : cv) EXPECT_EQ(c.total(), 500u);
  EXPECT_GT(cohen_kappa(cv[0]), 0.95);
  EXPECT_LT(cohen_kappa(cv[1]), 0.3);
  EXPECT_GT(cohen_kappa(cv[2]), 0.7);
  // Deterministic whatever the thread schedule.
  const std::vector<double> again = cross_validated_kappas(data.x, data.labels, folds, candidates);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(again[k], cohen_kappa(cv[k]));
  EXPECT_THROW(cross_validate(data.x, data.labels, folds, std::vector<SvmCandidate>{{{4}, {}}}),
               InvalidInput);
}

TEST(CrossValidation, KappasUntilPerfectStopAfterTheFirstPerfectCandidate) {
  // Columns 0 and 1 together separate the planted circle with its margin (kappa 1), the
  // noise columns do not.
  const test::PlantedData data = test::planted_circle(400, 2, 9);
  const std::vector<int> folds = stratified_folds(data.labels, 3, 1);
  const std::vector<SvmCandidate> candidates = {
      {{2}, {}}, {{2, 3}, {}}, {{0, 1}, {.c = 100}}, {{3}, {}}, {{0, 1, 2}, {.c = 100}}};
  const std::vector<double> all = cross_validated_kappas(data.x, data.labels, folds, candidates);
  ASSERT_EQ(all[2], 1);
  ASSERT_LT(all[0], 1);
  ASSERT_LT(all[1], 1);
  const int threads = omp_get_max_threads();
  for (const int n : {1, 2}) {
    omp_set_num_threads(n);
    const std::vector<double> until =
        cross_validated_kappas_until_perfect(data.x, data.labels, folds, candidates);
    ASSERT_EQ(until.size(), 5u);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(until[k], all[k]) << k;
    for (std::size_t k = 3; k < 5; ++k)
      EXPECT_EQ(until[k], -std::numeric_limits<double>::infinity());
  }
  omp_set_num_threads(threads);
  // Without a perfect one, every candidate is assessed.
  const std::vector<SvmCandidate> imperfect(candidates.begin(), candidates.begin() + 2);
  EXPECT_EQ(cross_validated_kappas_until_perfect(data.x, data.labels, folds, imperfect),
            std::vector<double>(all.begin(), all.begin() + 2));
}

}  // namespace
}  // namespace reliefseg
