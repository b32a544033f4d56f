#include "reliefseg/relief/classified_boundary.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "reliefseg/core/errors.h"
#include "reliefseg/synth/primitives.h"
#include "snake/snake_test_support.h"

namespace reliefseg {
namespace {

/// A plane with a raised disc of radius 0.25 and height 0.06 (a 0.03-wide smooth wall
/// outside it), the disc and its wall labelled relief as a classifier would roughly do.
struct DiscRelief {
  SurfaceMesh mesh = make_plane({.nx = 100, .ny = 100, .jitter = 0.3});
  std::vector<int> labels;
  static constexpr double kRadius = 0.25, kHeight = 0.06, kWall = 0.03;
  DiscRelief() {
    for (Vertex v : mesh.vertices()) {
      Vec3& p = mesh.position(v);
      const double r = std::hypot(p.x() - 0.5, p.y() - 0.5);
      const double t = std::clamp((kRadius + kWall - r) / kWall, 0.0, 1.0);
      p.z() = kHeight * t * t * (3 - 2 * t);
      labels.push_back(r < kRadius + 0.5 * kWall);
    }
  }
};

/// trace_classified_boundary with r = 0.08 (the texture radius) unless given.
ClassifiedBoundary trace_or_fail(const SurfaceMesh& mesh, std::span<const int> labels,
                                 const std::vector<Curve>& contours, BoundaryOptions options = {},
                                 const ClassifiedCoarseOptions& coarse = {}) {
  if (options.texture_radius == 0) options.texture_radius = 0.08;
  return trace_classified_boundary(SurfaceContext(mesh), labels, contours, options, coarse);
}

/// Its boundary, where no check refused the contours.
ReliefBoundary trace(const SurfaceMesh& mesh, std::span<const int> labels,
                     const std::vector<Curve>& contours, const BoundaryOptions& options = {},
                     const ClassifiedCoarseOptions& coarse = {}) {
  ClassifiedBoundary b = trace_or_fail(mesh, labels, contours, options, coarse);
  if (b.failure) ADD_FAILURE() << b.failure->message;
  return std::move(b.boundary);
}

TEST(ClassifiedBoundary, TwoPhasesFindTheFootOfARaisedDisc) {
  const DiscRelief scene;
  const ReliefBoundary b = trace(scene.mesh, scene.labels, {test::circle(0.5, 0.5, 0.45, 16)});
  ASSERT_EQ(b.final.size(), 1u);
  EXPECT_TRUE(b.height_estimated);
  EXPECT_NEAR(b.relief_height, DiscRelief::kHeight, 0.1 * DiscRelief::kHeight);
  EXPECT_TRUE(b.coarse_reports[0].converged);
  // Within 0.3 grid cells (0.01) of the foot on average (measured: 0.18; 0.47 before the move
  // out to the foot, as the integral planarity peaks a little up the wall; 0.72 with the
  // paper's balls of radius h), 1.5 at most.
  const double foot = DiscRelief::kRadius + DiscRelief::kWall;
  double sum = 0;
  for (const ClosestPoint& s : b.final[0].curve.snaxels) {
    const double off = std::abs(std::hypot(s.position.x() - 0.5, s.position.y() - 0.5) - foot);
    EXPECT_LT(off, 0.015);
    sum += off;
  }
  EXPECT_LT(sum / double(b.final[0].curve.size()), 0.003);
  // A given height is used as it is.
  const ReliefBoundary given =
      trace(scene.mesh, scene.labels, {test::circle(0.5, 0.5, 0.45, 16)}, {.relief_height = 0.05});
  EXPECT_FALSE(given.height_estimated);
  EXPECT_DOUBLE_EQ(given.relief_height, 0.05);
}

TEST(ClassifiedBoundary, OptimisationReachesTheFootAcrossAHaloOfFalseRelief) {
  // Labels 1.5 h too wide all round, as the classifier's halo on vase-bird: the coarse snake
  // stops 1.5 h outside the foot. The default reach (2 h) brings it to the foot; the paper's
  // h leaves it in the halo.
  DiscRelief scene;
  const double foot = DiscRelief::kRadius + DiscRelief::kWall;
  for (Vertex v : scene.mesh.vertices()) {
    const Vec3& p = scene.mesh.position(v);
    scene.labels[v.idx()] = std::hypot(p.x() - 0.5, p.y() - 0.5) < foot + 1.5 * DiscRelief::kHeight;
  }
  auto mean_offset = [&](double reach) {
    ClassifiedCoarseOptions coarse;
    coarse.spread.reach = reach;
    const ReliefBoundary b = trace(scene.mesh, scene.labels, {test::circle(0.5, 0.5, 0.45, 16)},
                                   {.relief_height = DiscRelief::kHeight}, coarse);
    double sum = 0;
    for (const ClosestPoint& s : b.final[0].curve.snaxels) {
      sum += std::abs(std::hypot(s.position.x() - 0.5, s.position.y() - 0.5) - foot);
    }
    return sum / double(b.final[0].curve.size());
  };
  EXPECT_EQ(ClassifiedCoarseOptions{}.spread.reach, 2);
  EXPECT_LT(mean_offset(2), 0.01);
  EXPECT_GT(mean_offset(1), 0.05);
  EXPECT_THROW(mean_offset(0), InvalidInput);
  BoundaryOptions no_ball;
  no_ball.optimisation.ball = 0;
  EXPECT_THROW(trace(scene.mesh, scene.labels, {test::circle(0.5, 0.5, 0.45, 16)}, no_ball),
               InvalidInput);
}

TEST(ClassifiedBoundary, AContourInAHoleFilledWithReliefLabelsIsLeftToTheOptimisation) {
  // A raised ring, its hole (foot at radius 0.07) labelled relief as the classifier's halo
  // fills narrow holes. The hole's contour has no label edge to move out to: left to the
  // coarse phase it would run out over the ring.
  DiscRelief scene;
  constexpr double kHoleFoot = 0.07, kWall = DiscRelief::kWall;
  for (Vertex v : scene.mesh.vertices()) {
    Vec3& p = scene.mesh.position(v);
    const double r = std::hypot(p.x() - 0.5, p.y() - 0.5);
    const double t = std::clamp((r - kHoleFoot) / kWall, 0.0, 1.0);
    p.z() = std::min(p.z(), DiscRelief::kHeight * t * t * (3 - 2 * t));
  }
  const ReliefBoundary b = trace(
      scene.mesh, scene.labels, {test::circle(0.5, 0.5, 0.45, 16), test::circle(0.5, 0.5, 0.04, 8)},
      {.relief_height = DiscRelief::kHeight});
  ASSERT_EQ(b.final.size(), 2u);
  EXPECT_EQ(b.final[1].side, SnakeSide::Outside);
  EXPECT_EQ(b.coarse_reports[1].iterations, 0);
  double sum = 0;
  for (const ClosestPoint& s : b.final[1].curve.snaxels) {
    sum += std::abs(std::hypot(s.position.x() - 0.5, s.position.y() - 0.5) - kHoleFoot);
  }
  EXPECT_LT(sum / double(b.final[1].curve.size()), 0.015);
}

TEST(ClassifiedBoundary, RefusesUnusableInput) {
  const DiscRelief scene;
  const std::vector<Curve> contour{test::circle(0.5, 0.5, 0.45, 16)};
  EXPECT_THROW(trace(scene.mesh, scene.labels, {}), InvalidInput);
  EXPECT_THROW(trace(scene.mesh, scene.labels, contour, {.texture_radius = -1}), InvalidInput);
  EXPECT_THROW(trace(scene.mesh, std::vector<int>{0, 1}, contour), InvalidInput);
  EXPECT_THROW(trace(scene.mesh, scene.labels, contour, {.relief_height = -1}), InvalidInput);
  // Nothing but background: no step to measure, and the message names the parameter to give.
  const std::vector<int> background(scene.mesh.n_vertices(), 0);
  try {
    trace(scene.mesh, background, contour);
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("give the relief height h"), std::string::npos);
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << "a CLI flag";
  }
}

TEST(ClassifiedBoundary, AContourOverReliefLabelsIsAFailureNotABoundary) {
  // A contour across the disc (its lower arc on the relief), and a contour on the background
  // whose labels say relief along 0.2 of it (a false relief patch, as spots too small for the
  // texture leave): the labels cannot tell the two apart, and both are refused, whatever h.
  const DiscRelief scene;
  std::vector<int> patch = scene.labels;
  for (Vertex v : scene.mesh.vertices()) {
    const Vec3& p = scene.mesh.position(v);
    if (std::abs(p.x() - 0.5) < 0.1 && p.y() < 0.1) patch[v.idx()] = 1;
  }
  const std::vector<std::pair<std::vector<int>, Curve>> cases{
      {scene.labels, test::circle(0.5, 0.75, 0.2, 16)}, {patch, test::circle(0.5, 0.5, 0.45, 16)}};
  for (const auto& [labels, contour] : cases) {
    for (double h : {0.0, DiscRelief::kHeight}) {
      const ClassifiedBoundary b =
          trace_or_fail(scene.mesh, labels, {contour}, {.relief_height = h});
      ASSERT_TRUE(b.failure);
      EXPECT_EQ(b.failure->reason, FailureReason::ContourOnRelief);
      EXPECT_NE(b.failure->message.find("contour 0 runs over"), std::string::npos);
      EXPECT_TRUE(b.boundary.final.empty());
    }
  }
  // The message says where: the middle of the stretch over the patch, at the circle's bottom.
  const ClassifiedBoundary over_patch =
      trace_or_fail(scene.mesh, patch, {test::circle(0.5, 0.5, 0.45, 16)});
  ASSERT_TRUE(over_patch.failure);
  const std::string& message = over_patch.failure->message;
  const std::size_t at = message.find("its middle at ");
  ASSERT_NE(at, std::string::npos) << message;
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(message.c_str() + at, "its middle at %lf %lf %lf", &x, &y, &z), 3);
  EXPECT_NEAR(x, 0.5, 0.03) << message;
  EXPECT_NEAR(y, 0.05, 0.03) << message;
  // The same contour with the patch's labels off: a boundary.
  EXPECT_FALSE(trace_or_fail(scene.mesh, scene.labels, {test::circle(0.5, 0.5, 0.45, 16)}).failure);
}

}  // namespace
}  // namespace reliefseg
