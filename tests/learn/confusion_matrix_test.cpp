#include "reliefseg/learn/confusion_matrix.h"

#include <gtest/gtest.h>

namespace reliefseg {
namespace {

TEST(ConfusionMatrix, KappaMatchesEquation13) {
  // Paper 000 eq. 13 with a = 40, b = 5, c = 10, d = 45 (M = 100).
  const double a = 40, b = 5, c = 10, d = 45, m = 100;
  const double chance = ((a + c) * (a + b) + (b + d) * (c + d)) / m;
  const double expected = ((a + d) - chance) / (m - chance);
  const ConfusionMatrix confusion{
      .true_relief = 40, .false_relief = 5, .false_background = 10, .true_background = 45};
  EXPECT_NEAR(cohen_kappa(confusion), expected, 1e-12);
}

TEST(ConfusionMatrix, AddCountsEachCellAndSums) {
  ConfusionMatrix m;
  m.add(true, true);
  m.add(false, true);
  m.add(false, true);
  m.add(true, false);
  m.add(false, false);
  EXPECT_EQ(m.true_relief, 1u);
  EXPECT_EQ(m.false_relief, 2u);
  EXPECT_EQ(m.false_background, 1u);
  EXPECT_EQ(m.true_background, 1u);
  m += m;
  EXPECT_EQ(m.total(), 10u);
  EXPECT_EQ(m.false_relief, 4u);
}

}  // namespace
}  // namespace reliefseg
