#include "reliefseg/texture/ball_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "reliefseg/texture/texture_features.h"

namespace reliefseg {
namespace {

TEST(BallMoments, MeanAndVarianceOfHandPickedValues) {
  BallMoments m;
  EXPECT_EQ(m.mean(), 0);
  EXPECT_EQ(m.variance(), 0);
  for (double x : {1.0, 2.0, 3.0, 6.0}) m.add(x);
  EXPECT_DOUBLE_EQ(m.mean(), 3.0);
  EXPECT_DOUBLE_EQ(m.variance(), (4 + 1 + 0 + 9) / 4.0);
  // One value repeated: the variance is 0, not a rounding residue below it.
  BallMoments same;
  for (int i = 0; i < 7; ++i) same.add(0.1);
  EXPECT_GE(same.variance(), 0);
  EXPECT_NEAR(same.variance(), 0, 1e-15);
}

TEST(BallHistograms, HandBuiltHistogram) {
  // Bins 0, 0, 1, 3: H = (1/2, 1/4, 0, 1/4).
  BallHistograms s(4);
  EXPECT_EQ(s.value(Measure::Energy), 0);  // empty
  s.add(0, -1);
  s.add(0, -1);
  s.add(1, -1);
  s.add(3, -1);
  EXPECT_DOUBLE_EQ(s.value(Measure::Energy), 0.25 + 0.0625 + 0.0625);
  EXPECT_DOUBLE_EQ(s.value(Measure::Entropy), 0.5 * 1 + 0.25 * 2 + 0.25 * 2);
  EXPECT_EQ(s.value(Measure::CoEnergy), 0);  // no pairs
}

TEST(BallHistograms, HandBuiltCooccurrence) {
  // Pairs (0,0), (0,1), (2,0), (0,1): C(0,0) = 1/4, C(0,1) = 1/2, C(2,0) = 1/4.
  BallHistograms s(3);
  s.add(0, 0);
  s.add(0, 1);
  s.add(2, 0);
  s.add(0, 1);
  EXPECT_DOUBLE_EQ(s.value(Measure::CoEnergy), 1.0 / 16 + 1.0 / 4 + 1.0 / 16);
  EXPECT_DOUBLE_EQ(s.value(Measure::CoEntropy), 0.25 * 2 + 0.5 * 1 + 0.25 * 2);
  EXPECT_DOUBLE_EQ(s.value(Measure::Contrast), 0.25 * 0 + 0.5 * 1 + 0.25 * 4);
  EXPECT_DOUBLE_EQ(s.value(Measure::Homogeneity), 0.25 + 0.5 / 2 + 0.25 / 5);
  // After a reset only what is added again counts.
  s.reset();
  s.add(1, 1);
  EXPECT_DOUBLE_EQ(s.value(Measure::CoEnergy), 1.0);
  EXPECT_DOUBLE_EQ(s.value(Measure::Entropy), 0.0);
}

}  // namespace
}  // namespace reliefseg
