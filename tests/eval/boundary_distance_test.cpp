#include "reliefseg/eval/boundary_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reliefseg/core/errors.h"

namespace reliefseg {
namespace {

Curve circle(double radius, int n) {
  Curve c{.closed = true};
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    c.points.emplace_back(radius * std::cos(a), radius * std::sin(a), 0);
  }
  return c;
}

TEST(BoundaryDistance, ParallelSegmentsAreTheirSpacingApart) {
  const std::vector<Curve> a = {{.closed = false, .points = {{0, 0, 0}, {10, 0, 0}}}};
  const std::vector<Curve> b = {{.closed = false, .points = {{0, 0.5, 0}, {10, 0.5, 0}}}};
  const BoundaryDistance d = boundary_distance(a, b, 0.1, 0.25);  // in units of 0.25
  EXPECT_NEAR(d.predicted_to_truth.mean, 2.0, 1e-12);
  EXPECT_NEAR(d.predicted_to_truth.p95, 2.0, 1e-12);
  EXPECT_NEAR(d.truth_to_predicted.mean, 2.0, 1e-12);
}

TEST(BoundaryDistance, ConcentricCirclesAndAnOutlier) {
  // Dense polygons: the distance between them is the radius difference up to chord sag.
  const BoundaryDistance d = boundary_distance({circle(1.1, 2000)}, {circle(1.0, 2000)}, 0.01, 1.0);
  EXPECT_NEAR(d.predicted_to_truth.mean, 0.1, 1e-5);
  EXPECT_NEAR(d.truth_to_predicted.p95, 0.1, 1e-5);
  // A far excursion on one side shows in that direction's 95th percentile, not the other's.
  const std::vector<Curve> truth = {{.closed = false, .points = {{0, 0, 0}, {100, 0, 0}}}};
  const std::vector<Curve> predicted = {
      {.closed = false, .points = {{0, 0, 0}, {90, 0, 0}, {90, 5, 0}, {100, 5, 0}}}};
  const BoundaryDistance e = boundary_distance(predicted, truth, 0.05, 1.0);
  EXPECT_NEAR(e.predicted_to_truth.p95, 5.0, 1e-9);
  EXPECT_LT(e.predicted_to_truth.mean, 1.0);
  EXPECT_GT(e.truth_to_predicted.p95, 4.0);
}

TEST(BoundaryDistance, RefusesEmptyBoundaries) {
  EXPECT_THROW(boundary_distance({}, {circle(1, 8)}, 0.1, 1), InvalidInput);
  EXPECT_THROW(boundary_distance({circle(1, 8)}, {circle(1, 8)}, 0, 1), InvalidInput);
  // A point 1e8 away: 1e9 samples at this spacing, refused (the count overflowed an int).
  Curve far = circle(1, 8);
  far.points[0] = Vec3(1e8, 0, 0);
  EXPECT_THROW(boundary_distance({far}, {circle(1, 8)}, 0.1, 1), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
