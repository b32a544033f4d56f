#include "reliefseg/snake/pinch_split.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

/// Two discs of radius 0.12 about (0.3, 0.5) and (0.7, 0.5) on a plane, and a closed snake
/// (counter-clockwise seen from +z) around both, joined by a corridor of half-width 0.005
/// between them: what a snake shrinking around two reliefs comes to.
struct Dumbbell {
  SurfaceMesh mesh = make_plane({.nx = 80, .ny = 80});
  ClosestPointQuery surface{mesh};
  VertexData<Vec3> normals = vertex_normals(mesh);
  static constexpr double kRadius = 0.12, kHalfWidth = 0.005, kSpacing = 0.02;
  SnakeCurve snake;

  Dumbbell() {
    const double alpha = std::asin(kHalfWidth / kRadius);
    arc(0.3, alpha, 2 * std::numbers::pi - alpha);  // the left disc, all but its right side
    line(0.3 + kRadius * std::cos(alpha), 0.7 - kRadius * std::cos(alpha), 0.5 - kHalfWidth);
    arc(0.7, std::numbers::pi + alpha, 3 * std::numbers::pi - alpha);  // the right disc
    line(0.7 - kRadius * std::cos(alpha), 0.3 + kRadius * std::cos(alpha), 0.5 + kHalfWidth);
  }
  static bool in_a_disc(const Vec3& p) {
    return (p - Vec3(0.3, 0.5, 0)).norm() < kRadius || (p - Vec3(0.7, 0.5, 0)).norm() < kRadius;
  }

 private:
  void add(double x, double y) { snake.snaxels.push_back(surface.closest(Vec3(x, y, 0))); }
  void arc(double cx, double from, double to) {
    const int n = int(std::ceil((to - from) * kRadius / kSpacing));
    for (int k = 0; k < n; ++k) {
      const double t = from + (to - from) * k / n;
      add(cx + kRadius * std::cos(t), 0.5 + kRadius * std::sin(t));
    }
  }
  void line(double x0, double x1, double y) {
    const int n = int(std::ceil(std::abs(x1 - x0) / kSpacing));
    for (int k = 0; k < n; ++k) add(x0 + (x1 - x0) * k / n, y);
  }
};

Vec3 centroid(const SnakeCurve& c) {
  Vec3 sum = Vec3::Zero();
  for (const ClosestPoint& s : c.snaxels) sum += s.position;
  return sum / double(c.size());
}

TEST(PinchSplit, ASnakeAroundTwoDiscsSplitsAtTheCorridorBetweenThem) {
  const Dumbbell d;
  const auto background = [](const Vec3& p) { return !Dumbbell::in_a_disc(p); };
  const auto any = [](const SnakeCurve&) { return true; };
  const std::vector<SnakeCurve> parts =
      split_pinches(d.snake, d.mesh, d.normals, 0.015, background, any);
  ASSERT_EQ(parts.size(), 2u);
  std::vector<double> xs;
  for (const SnakeCurve& part : parts) {
    EXPECT_TRUE(part.closed);
    xs.push_back(centroid(part).x());
    // The corridor's strands are dropped: each part ends near its disc.
    for (const ClosestPoint& s : part.snaxels) {
      EXPECT_TRUE(std::abs(s.position.x() - 0.5) > 0.2 - Dumbbell::kRadius - 0.02)
          << s.position.transpose();
    }
  }
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(xs[0], 0.3, 0.03);
  EXPECT_NEAR(xs[1], 0.7, 0.03);
}

TEST(PinchSplit, NoSplitWhereTheCorridorIsReliefOrAPartIsRefused) {
  const Dumbbell d;
  const auto any = [](const SnakeCurve&) { return true; };
  // Relief between the strands (a thin part of the relief, not a pinch).
  const auto nowhere = [](const Vec3&) { return false; };
  EXPECT_EQ(split_pinches(d.snake, d.mesh, d.normals, 0.015, nowhere, any).size(), 1u);
  // A part that encloses no relief.
  const auto background = [](const Vec3& p) { return !Dumbbell::in_a_disc(p); };
  const auto none = [](const SnakeCurve&) { return false; };
  EXPECT_EQ(split_pinches(d.snake, d.mesh, d.normals, 0.015, background, none).size(), 1u);
  // Strands farther apart than the gap.
  EXPECT_EQ(split_pinches(d.snake, d.mesh, d.normals, 0.008, background, any).size(), 1u);
}

TEST(PinchSplit, NoSplitInANarrowGapEnteredFromOutside) {
  // A disc of radius 0.3 about (0.5, 0.5) with a slot of half-width 0.005 cut into it from its
  // right side to x = 0.45: the snake's strands in the slot face away from each other, with
  // the background between them outside the curve (a gap between an arm and a head).
  const SurfaceMesh mesh = make_plane({.nx = 80, .ny = 80});
  const ClosestPointQuery surface(mesh);
  const VertexData<Vec3> normals = vertex_normals(mesh);
  const double radius = 0.3, half = 0.005, alpha = std::asin(half / radius);
  SnakeCurve snake;
  auto add = [&](double x, double y) { snake.snaxels.push_back(surface.closest(Vec3(x, y, 0))); };
  for (int k = 0; k < 90; ++k) {
    const double t = alpha + (2 * std::numbers::pi - 2 * alpha) * k / 90;
    add(0.5 + radius * std::cos(t), 0.5 + radius * std::sin(t));
  }
  const double mouth = 0.5 + radius * std::cos(alpha);
  for (int k = 0; k < 20; ++k) add(mouth + (0.45 - mouth) * k / 20, 0.5 - half);
  for (int k = 0; k < 20; ++k) add(0.45 + (mouth - 0.45) * k / 20, 0.5 + half);
  const auto yes = [](const auto&) { return true; };
  EXPECT_EQ(split_pinches(snake, mesh, normals, 0.015, yes, yes).size(), 1u);
}

TEST(PinchSplit, RefusesOpenCurvesAndABadGap) {
  const Dumbbell d;
  const auto yes = [](const auto&) { return true; };
  SnakeCurve open = d.snake;
  open.closed = false;
  EXPECT_THROW(split_pinches(open, d.mesh, d.normals, 0.015, yes, yes), InvalidInput);
  EXPECT_THROW(split_pinches(d.snake, d.mesh, d.normals, 0, yes, yes), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
