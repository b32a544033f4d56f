#include "reliefseg/learn/feature_scaling.h"

#include <gtest/gtest.h>

namespace reliefseg {
namespace {

TEST(FeatureScaling, MapsEachColumnRangeToMinusOnePlusOne) {
  Eigen::MatrixXd x(3, 3);
  x << 2, -10, 7,  //
      4, 10, 7,    //
      3, 0, 7;
  const FeatureScaling scaling(x);
  EXPECT_EQ(scaling.dimension(), 3);
  EXPECT_DOUBLE_EQ(scaling.scale(0, 2), -1);
  EXPECT_DOUBLE_EQ(scaling.scale(0, 4), 1);
  EXPECT_DOUBLE_EQ(scaling.scale(0, 3), 0);
  EXPECT_DOUBLE_EQ(scaling.scale(1, 5), 0.5);
  EXPECT_DOUBLE_EQ(scaling.scale(0, 6), 3);  // outside the fitted range: extrapolated
  EXPECT_DOUBLE_EQ(scaling.scale(2, 7), 0);  // constant column
  EXPECT_DOUBLE_EQ(scaling.scale(2, 100), 0);
}

}  // namespace
}  // namespace reliefseg
