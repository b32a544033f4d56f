#include "reliefseg/snake/snake_curve.h"

#include <gtest/gtest.h>

#include "reliefseg/core/errors.h"
#include "reliefseg/synth/primitives.h"
#include "snake/snake_test_support.h"

namespace reliefseg {
namespace {

TEST(SnakeCurve, InitialSnakeFollowsTheSurfaceBetweenTheUsersPoints) {
  const SurfaceMesh plane = make_plane({.nx = 40, .ny = 40});
  const ClosestPointQuery surface(plane);
  // A square along grid lines: the edge paths are its sides, length 4 x 0.5.
  const Curve square{.closed = true,
                     .points = {Vec3(0.25, 0.25, 0), Vec3(0.75, 0.25, 0), Vec3(0.75, 0.75, 0),
                                Vec3(0.25, 0.75, 0)}};
  const SnakeCurve snake = initial_snake(plane, surface, square, 0.05);
  EXPECT_TRUE(snake.closed);
  EXPECT_EQ(snake.size(), 40u);
  EXPECT_NEAR(curve_length(snake), 2.0, 1e-9);
  for (std::size_t i = 0; i < snake.size(); ++i) {
    EXPECT_NEAR((snake.position(snake.next(i)) - snake.position(i)).norm(), 0.05, 1e-9) << i;
    EXPECT_LT(snake.snaxels[i].distance, 1e-12);
    const Vec3& p = snake.position(i);
    const double to_side = std::min({std::abs(p.x() - 0.25), std::abs(p.x() - 0.75),
                                     std::abs(p.y() - 0.25), std::abs(p.y() - 0.75)});
    EXPECT_LT(to_side, 1e-9) << p.transpose();
  }
}

TEST(SnakeCurve, OpenCurvesEndOnTheBorder) {
  const SurfaceMesh plane = make_plane({.nx = 20, .ny = 20, .jitter = 0.3});
  const ClosestPointQuery surface(plane);
  // An end on the border stays; one short of it (two edge lengths) goes on to it.
  const Curve line{.closed = false, .points = {Vec3(0, 0.5, 0), Vec3(0.9, 0.52, 0)}};
  const SnakeCurve snake = initial_snake(plane, surface, line, 0.1);
  EXPECT_FALSE(snake.closed);
  EXPECT_TRUE(snake.position(0).isApprox(line.points[0], 1e-12));
  EXPECT_LT((snake.position(snake.size() - 1) - Vec3(1, 0.52, 0)).norm(), 1e-9);
  EXPECT_NEAR(curve_length(snake), 1.0, 0.05);
  EXPECT_EQ(snake.previous(0), 0u);
  EXPECT_EQ(snake.next(snake.size() - 1), snake.size() - 1);
  // Resampling a resampled curve changes little (it cuts the corners of the edge path).
  const SnakeCurve again = resample(surface, snake, 0.1);
  EXPECT_EQ(again.size(), snake.size());
  EXPECT_NEAR(curve_length(again), curve_length(snake), 0.005 * curve_length(snake));
  const Curve written = to_curve(snake);
  EXPECT_EQ(written.points.size(), snake.size());
}

TEST(SnakeCurve, ResamplingACircleSpacesItsSnaxelsEvenly) {
  const SurfaceMesh plane = make_plane({.nx = 30, .ny = 30});
  const ClosestPointQuery surface(plane);
  SnakeCurve fine{.closed = true};
  for (const Vec3& p : test::circle(0.5, 0.5, 0.3, 500).points)
    fine.snaxels.push_back(surface.closest(p));
  const SnakeCurve coarse = resample(surface, fine, 0.1);
  EXPECT_EQ(coarse.size(), 19u);  // 2 pi 0.3 / 0.1 = 18.85
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    EXPECT_NEAR((coarse.position(i) - Vec3(0.5, 0.5, 0)).norm(), 0.3, 1e-4);
  }
}

TEST(SnakeCurve, RefusesUnusableContours) {
  const SurfaceMesh plane = make_plane({.nx = 10, .ny = 10});
  const ClosestPointQuery surface(plane);
  const Curve two{.closed = true, .points = {Vec3(0.2, 0.2, 0), Vec3(0.8, 0.8, 0)}};
  EXPECT_THROW(initial_snake(plane, surface, two, 0.1), InvalidInput);
  const Curve far{.closed = false, .points = {Vec3(0.2, 0.2, 0), Vec3(0.8, 0.8, 5)}};
  EXPECT_THROW(initial_snake(plane, surface, far, 0.1), InvalidInput);
  const Curve line{.closed = false, .points = {Vec3(0.2, 0.2, 0), Vec3(0.8, 0.8, 0)}};
  EXPECT_THROW(initial_snake(plane, surface, line, 0), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
