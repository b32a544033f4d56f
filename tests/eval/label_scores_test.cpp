#include "reliefseg/eval/label_scores.h"

#include <gtest/gtest.h>

#include <vector>

#include "reliefseg/core/errors.h"

namespace reliefseg {
namespace {

TEST(LabelScores, HandComputedKappaAndIou) {
  // 20 true relief, 5 false relief, 10 false background, 65 true background:
  // p_o = 0.85, p_e = 0.25 * 0.30 + 0.75 * 0.70 = 0.6, kappa = 0.25 / 0.4 = 0.625.
  std::vector<int> truth, predicted;
  auto add = [&](int n, int t, int p) {
    for (int i = 0; i < n; ++i) truth.push_back(t), predicted.push_back(p);
  };
  add(20, 1, 1);
  add(5, 0, 1);
  add(10, 1, 0);
  add(65, 0, 0);
  const LabelScores s = score_labels(truth, predicted);
  EXPECT_EQ(s.confusion.true_relief, 20u);
  EXPECT_EQ(s.confusion.false_relief, 5u);
  EXPECT_EQ(s.confusion.false_background, 10u);
  EXPECT_EQ(s.confusion.true_background, 65u);
  EXPECT_NEAR(s.kappa, 0.625, 1e-12);
  EXPECT_NEAR(s.iou, 20.0 / 35.0, 1e-12);
  EXPECT_NEAR(s.accuracy, 0.85, 1e-12);
}

TEST(LabelScores, PerfectInvertedAndChanceAgreement) {
  const std::vector<int> truth = {1, 1, 0, 0};
  EXPECT_DOUBLE_EQ(score_labels(truth, truth).kappa, 1.0);
  EXPECT_DOUBLE_EQ(score_labels(truth, std::vector<int>{0, 0, 1, 1}).kappa, -1.0);
  // Predicting independently of the truth: p_o = p_e = 0.5.
  EXPECT_NEAR(score_labels(truth, std::vector<int>{1, 0, 1, 0}).kappa, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(score_labels(std::vector<int>{0, 0}, std::vector<int>{0, 0}).kappa, 1.0);
}

TEST(LabelScores, RefusesMismatchedOrNonBinaryLabels) {
  EXPECT_THROW(score_labels(std::vector<int>{1, 0}, std::vector<int>{1}), InvalidInput);
  EXPECT_THROW(score_labels(std::vector<int>{1, 2}, std::vector<int>{1, 0}), InvalidInput);
  EXPECT_THROW(score_labels(std::vector<int>{}, std::vector<int>{}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
