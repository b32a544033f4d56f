#include "reliefseg/learn/feature_selection.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "learn/learn_fixtures.h"
#include "reliefseg/learn/cross_validation.h"
#include "reliefseg/learn/svm_grid_search.h"

namespace reliefseg {
namespace {

TEST(FeatureSelection, SffsFindsThePlantedPairAmongNoise) {
  // Neither informative column separates the classes alone; together they do exactly.
  test::PlantedData data = test::planted_circle(800, 12, 11);
  // Move the informative columns to the middle so their position is no hint.
  data.x.col(0).swap(data.x.col(5));
  data.x.col(1).swap(data.x.col(9));
  const std::vector<int> folds = stratified_folds(data.labels, 5, 1);
  const FeatureSubset selected = sffs(data.x, data.labels, folds, {.svm = {.c = 100}});
  std::vector<Eigen::Index> columns = selected.columns;
  std::sort(columns.begin(), columns.end());
  EXPECT_EQ(columns, (std::vector<Eigen::Index>{5, 9}));
  EXPECT_GT(selected.kappa, 0.97);
  ASSERT_FALSE(selected.trace.empty());
  EXPECT_EQ(selected.trace.back().kappa, selected.kappa);
  // All 14 single columns (none separates the classes), then the pairs with the first one
  // in column order up to its partner, which separates them: no pair can beat kappa 1.
  ASSERT_EQ(selected.kappa, 1);
  const Eigen::Index first = selected.trace.front().column, partner = 14 - first;
  EXPECT_EQ(selected.evaluations, std::size_t(14 + partner + (partner < first ? 1 : 0)));
}

TEST(FeatureSelection, StopsAtTheFirstColumnThatSeparatesTheClasses) {
  // Columns 3 and 30 each separate the classes (cross-validated kappa 1), the others do not:
  // the search takes column 3, the first of the highest, having assessed columns 0-3 alone,
  // and adds nothing to a perfect set.
  const test::PlantedData data = test::planted_circle(600, 40, 23);
  Eigen::MatrixXd x = data.x;
  for (int i = 0; i < x.rows(); ++i) {
    x(i, 3) = data.labels[std::size_t(i)] ? 1 + 0.1 * data.x(i, 5) : -1 + 0.1 * data.x(i, 6);
    x(i, 30) = -x(i, 3);
  }
  const std::vector<int> folds = stratified_folds(data.labels, 3, 1);
  const FeatureSubset selected = sffs(x, data.labels, folds);
  EXPECT_EQ(selected.columns, (std::vector<Eigen::Index>{3}));
  EXPECT_EQ(selected.kappa, 1);
  EXPECT_EQ(selected.trace.size(), 1u);
  EXPECT_EQ(selected.evaluations, 4u);
}

TEST(FeatureSelection, FloatingStepRemovesAColumnMadeRedundant) {
  // Column 0 alone is a fair predictor (the label with 25% flipped), but columns 1 and 2
  // together give the label exactly: SFFS picks 0 first, then 1 and 2, then drops 0.
  const test::PlantedData circle = test::planted_circle(800, 3, 21);
  Eigen::MatrixXd x(800, 4);
  x.col(1) = circle.x.col(0);
  x.col(2) = circle.x.col(1);
  x.col(3) = circle.x.col(2);
  std::mt19937 random(5);
  for (int i = 0; i < 800; ++i) {
    const bool flip = std::uniform_real_distribution<double>(0, 1)(random) < 0.15;
    x(i, 0) = (circle.labels[std::size_t(i)] != flip ? 1.0 : -1.0) +
              0.1 * std::normal_distribution<double>()(random);
  }
  const std::vector<int> folds = stratified_folds(circle.labels, 5, 1);
  const FeatureSubset selected = sffs(x, circle.labels, folds, {.svm = {.c = 100}});
  EXPECT_EQ(selected.trace.front().column, 0);
  std::vector<Eigen::Index> columns = selected.columns;
  std::sort(columns.begin(), columns.end());
  EXPECT_EQ(columns, (std::vector<Eigen::Index>{1, 2}));
  EXPECT_TRUE(std::any_of(selected.trace.begin(), selected.trace.end(), [](const SelectionStep& s) {
    return s.move == SelectionStep::Move::Remove && s.column == 0;
  }));
}

TEST(FeatureSelection, SingleFeatureKappasRankTheInformativeColumn) {
  test::PlantedData data = test::planted_circle(600, 3, 13);
  data.x.col(1) = data.x.col(0).array().square() + data.x.col(1).array().square();  // r^2
  const std::vector<int> folds = stratified_folds(data.labels, 5, 2);
  const std::vector<double> kappas = single_feature_kappas(data.x, data.labels, folds);
  ASSERT_EQ(kappas.size(), 5u);
  EXPECT_GT(kappas[1], 0.95);
  for (int j : {2, 3, 4}) EXPECT_LT(kappas[std::size_t(j)], 0.3) << j;
}

TEST(SvmGridSearch, BeatsOrMatchesTheDefaultsAndPicksAGridPoint) {
  const test::PlantedData data = test::planted_circle(400, 0, 17);
  const std::vector<int> folds = stratified_folds(data.labels, 5, 3);
  const GridSearchResult search = grid_search_svm(data.x, data.labels, folds);
  EXPECT_EQ(search.grid.size(), 8u * 7u);
  const double defaults = cross_validated_kappas(data.x, data.labels, folds,
                                                 std::vector<SvmCandidate>{{{0, 1}, {}}})[0];
  EXPECT_GE(search.best.kappa, defaults);
  EXPECT_GT(search.best.kappa, 0.97);
  for (const GridPoint& p : search.grid) EXPECT_LE(p.kappa, search.best.kappa);
}

}  // namespace
}  // namespace reliefseg
