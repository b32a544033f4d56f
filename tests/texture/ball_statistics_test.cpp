#include "reliefseg/texture/ball_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "reliefseg/texture/texture_features.h"

namespace reliefseg {
namespace {

TEST(BallStatistics, HandBuiltHistogram) {
  // Values 1, 2, 3, 6 in bins 0, 0, 1, 3: H = (1/2, 1/4, 0, 1/4).
  BallStatistics s(4);
  s.add(1, 0, -1);
  s.add(2, 0, -1);
  s.add(3, 1, -1);
  s.add(6, 3, -1);
  EXPECT_DOUBLE_EQ(s.value(Measure::Mean), 3.0);
  EXPECT_DOUBLE_EQ(s.value(Measure::Variance), (4 + 1 + 0 + 9) / 4.0);
  EXPECT_DOUBLE_EQ(s.value(Measure::Energy), 0.25 + 0.0625 + 0.0625);
  EXPECT_DOUBLE_EQ(s.value(Measure::Entropy), 0.5 * 1 + 0.25 * 2 + 0.25 * 2);
  EXPECT_EQ(s.value(Measure::CoEnergy), 0);  // no pairs
}

TEST(BallStatistics, HandBuiltCooccurrence) {
  // Pairs (0,0), (0,1), (2,0), (0,1): C(0,0) = 1/4, C(0,1) = 1/2, C(2,0) = 1/4.
  BallStatistics s(3);
  s.add(0, 0, 0);
  s.add(0, 0, 1);
  s.add(0, 2, 0);
  s.add(0, 0, 1);
  EXPECT_DOUBLE_EQ(s.value(Measure::CoEnergy), 1.0 / 16 + 1.0 / 4 + 1.0 / 16);
  EXPECT_DOUBLE_EQ(s.value(Measure::CoEntropy), 0.25 * 2 + 0.5 * 1 + 0.25 * 2);
  EXPECT_DOUBLE_EQ(s.value(Measure::Contrast), 0.25 * 0 + 0.5 * 1 + 0.25 * 4);
  EXPECT_DOUBLE_EQ(s.value(Measure::Homogeneity), 0.25 + 0.5 / 2 + 0.25 / 5);
  // After a reset only what is added again counts.
  s.reset();
  s.add(5, 1, 1);
  EXPECT_DOUBLE_EQ(s.value(Measure::CoEnergy), 1.0);
  EXPECT_DOUBLE_EQ(s.value(Measure::Entropy), 0.0);
  EXPECT_DOUBLE_EQ(s.value(Measure::Mean), 5.0);
}

TEST(BallStatistics, MomentsOnlyKeepMeanAndVariance) {
  BallStatistics s(4, /*histograms=*/false);
  s.add(1, 0, 1);
  s.add(3, 2, 3);
  EXPECT_DOUBLE_EQ(s.value(Measure::Mean), 2.0);
  EXPECT_DOUBLE_EQ(s.value(Measure::Variance), 1.0);
  EXPECT_EQ(s.value(Measure::Energy), 0);
  EXPECT_EQ(s.value(Measure::CoEnergy), 0);
}

}  // namespace
}  // namespace reliefseg
