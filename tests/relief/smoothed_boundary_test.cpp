#include "reliefseg/relief/smoothed_boundary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/synth/primitives.h"
#include "reliefseg/synth/relief_scene.h"
#include "snake/snake_test_support.h"
#include "test_support.h"

namespace reliefseg {
namespace {

/// A raised disc of radius 0.25 and height h (a 0.03-wide smooth wall outside it) on a plane
/// whose background carries egg-box texture of amplitude a and period 0.08 (8 mean edges) or
/// as given.
struct TexturedDisc {
  static constexpr double kRadius = 0.25, kWall = 0.03, kPeriod = 0.08;
  static constexpr PlaneOptions kGrid{.nx = 100, .ny = 100, .jitter = 0.3};
  SurfaceMesh mesh = make_plane(kGrid);
  explicit TexturedDisc(double h, double a = 0.01, double period = kPeriod) {
    for (Vertex v : mesh.vertices()) {
      Vec3& p = mesh.position(v);
      const double r = std::hypot(p.x() - 0.5, p.y() - 0.5);
      const double t = std::clamp((kRadius + kWall - r) / kWall, 0.0, 1.0);
      const double w = 2 * std::numbers::pi / period;
      p.z() = h * t * t * (3 - 2 * t) + (1 - t) * a * std::sin(w * p.x()) * std::sin(w * p.y());
    }
  }
  bool inside(const Vec3& p) const {
    return std::hypot(p.x() - 0.5, p.y() - 0.5) < kRadius + kWall;
  }
};

const BoundaryOptions kOptions{.texture_radius = TexturedDisc::kPeriod};

SmoothedBoundary trace(const SurfaceMesh& mesh, const std::vector<Curve>& contours,
                       const SmoothedCoarseOptions& coarse = {}) {
  return trace_smoothed_boundary(SurfaceContext(mesh), contours, kOptions, coarse);
}

TEST(SmoothedBoundary, FindsTheFootOfADiscOnATexturedPlane) {
  const TexturedDisc scene(0.06);
  const SmoothedBoundary s = trace(scene.mesh, {test::circle(0.5, 0.5, 0.45, 16)});
  ASSERT_FALSE(s.failure) << s.failure->message;
  EXPECT_EQ(s.smoothing_iterations,
            default_smoothing_iterations(TexturedDisc::kPeriod, mean_edge_length(scene.mesh)));
  EXPECT_EQ(s.smoothed.n_vertices(), scene.mesh.n_vertices());
  const ReliefBoundary& b = s.boundary;
  ASSERT_EQ(b.final.size(), 1u);
  EXPECT_TRUE(b.height_estimated);
  EXPECT_NEAR(b.relief_height, 0.06, 0.006);
  EXPECT_NEAR(s.step.height, 0.06, 0.006);
  EXPECT_GT(s.step_support, 0.9);
  // The egg box spreads its offsets over 2 a = 0.02 (a little less, sampled on vertices).
  EXPECT_NEAR(s.step.texture, 0.02, 0.004);
  // Distances to the foot (grid cell 0.01): the coarse contour mapped back from the smoothed
  // mesh (measured: mean 0.012, worst 0.096), the final one (0.0062, 0.032; 0.0044, 0.026
  // when every turned frame was found again, docs/snakes.md).
  const double foot = TexturedDisc::kRadius + TexturedDisc::kWall;
  const auto off_foot = [&](const Contour& contour) {
    double sum = 0, worst = 0;
    for (const ClosestPoint& p : contour.curve.snaxels) {
      const double off = std::abs(std::hypot(p.position.x() - 0.5, p.position.y() - 0.5) - foot);
      sum += off, worst = std::max(worst, off);
    }
    return std::pair{sum / double(contour.curve.size()), worst};
  };
  EXPECT_LT(off_foot(b.coarse[0]).first, 0.02);
  EXPECT_LT(off_foot(b.final[0]).first, 0.0075);
  EXPECT_LT(off_foot(b.final[0]).second, 0.038);
  // The region the final contour bounds: measured 88 of 10,201 vertices on the wrong side.
  const std::vector<int> region = contour_region(scene.mesh, b.final);
  std::size_t wrong = 0;
  for (Vertex v : scene.mesh.vertices()) {
    wrong += region[v.idx()] != int(scene.inside(scene.mesh.position(v)));
  }
  EXPECT_LT(wrong, scene.mesh.n_vertices() / 70);
}

TEST(SmoothedBoundary, SaysSoWhenTheStepIsNoHigherThanTheTexture) {
  const std::vector<Curve> contour{test::circle(0.5, 0.5, 0.45, 16)};
  // A step no higher than the texture (0.012 against 0.02): the snake finds nothing that holds
  // it (measured: it runs out of iterations).
  const TexturedDisc weak(0.012, 0.01);
  EXPECT_TRUE(trace(weak.mesh, contour).failure);
  // No relief at all.
  const TexturedDisc flat(0, 0.01);
  EXPECT_TRUE(trace(flat.mesh, contour).failure);
  // The clear step (0.06 over 0.02) against a demand of 4 times the texture.
  const TexturedDisc clear(0.06);
  const std::optional<Failure> failure = trace(clear.mesh, contour, {.min_step_ratio = 4}).failure;
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->reason, FailureReason::StepBelowTexture);
  EXPECT_NE(failure->message.find("is not 4 times higher than the texture"), std::string::npos)
      << failure->message;
}

TEST(SmoothedBoundary, AContourInAHoleMovesOutToItsWall) {
  // A ring 0.15 < r < 0.3 raised by 0.06, its walls (0.03 wide) outside it: feet at 0.12 and
  // 0.33. One contour around it, one in its hole 0.04 off the inner foot: a growing snake's
  // tension and bending hold it back, so it starts near the wall (from r = 0.04, 0.08 off, it
  // stays where it is, measured).
  SurfaceMesh mesh = make_plane(TexturedDisc::kGrid);
  for (Vertex v : mesh.vertices()) {
    Vec3& p = mesh.position(v);
    const double r = std::hypot(p.x() - 0.5, p.y() - 0.5);
    const double d = std::min(r - 0.15, 0.3 - r);  // > 0 on the ring's top
    const double t = std::clamp(d / 0.03 + 1, 0.0, 1.0);
    p.z() = 0.06 * t * t * (3 - 2 * t);
  }
  const SmoothedBoundary s =
      trace(mesh, {test::circle(0.5, 0.5, 0.45, 16), test::circle(0.5, 0.5, 0.08, 12)});
  ASSERT_FALSE(s.failure) << s.failure->message;
  ASSERT_EQ(s.boundary.final.size(), 2u);
  EXPECT_EQ(s.boundary.final[0].side, SnakeSide::Enclosed);
  EXPECT_EQ(s.boundary.final[1].side, SnakeSide::Outside);
  for (std::size_t k = 0; k < 2; ++k) {
    double mean_r = 0;
    for (const ClosestPoint& p : s.boundary.final[k].curve.snaxels) {
      mean_r += std::hypot(p.position.x() - 0.5, p.position.y() - 0.5);
    }
    EXPECT_NEAR(mean_r / double(s.boundary.final[k].curve.size()), k == 0 ? 0.33 : 0.12, 0.006)
        << k;
  }
}

TEST(SmoothedBoundary, OpenContoursMoveTowardsTheRisingSide) {
  // A band 0.3 < y < 0.7 raised by 0.06 across the plane, two open contours beside it.
  SurfaceMesh mesh = make_plane({.nx = 100, .ny = 100, .jitter = 0.3});
  for (Vertex v : mesh.vertices()) {
    Vec3& p = mesh.position(v);
    const double d = std::min(p.y() - 0.3, 0.7 - p.y());  // > 0 inside the band
    const double t = std::clamp(d / 0.03 + 1, 0.0, 1.0);
    p.z() = 0.06 * t * t * (3 - 2 * t);
  }
  const Curve below{.closed = false, .points = {Vec3(0, 0.15, 0), Vec3(1, 0.15, 0)}};
  const Curve above{.closed = false, .points = {Vec3(1, 0.85, 0), Vec3(0, 0.85, 0)}};
  const SmoothedBoundary s = trace(mesh, {below, above});
  ASSERT_FALSE(s.failure) << s.failure->message;
  // Each moves up to the band's foot, y = 0.27 below and 0.73 above (measured 0.2665, 0.7337).
  for (std::size_t k = 0; k < 2; ++k) {
    double mean_y = 0;
    for (const ClosestPoint& p : s.boundary.final[k].curve.snaxels) mean_y += p.position.y();
    EXPECT_NEAR(mean_y / double(s.boundary.final[k].curve.size()), k == 0 ? 0.27 : 0.73, 0.006);
  }
}

// band-grooves' open contours lie 3 h (7.2 mm) out from the band; with r = 1.2 mm, 4 r falls
// short of it, and the rise across each contour is read on to half the gap between them: the
// band is found (read at r, 2 r and 4 r alone, the run failed: no step across 4% of the final
// contours).
TEST(SmoothedBoundary, AnOpenContoursSideIsReadOnAcrossTheBandWhereFourRFallShort) {
  const ReliefScene scene = make_scene(find_scene("band-grooves"), {.vertices = 20000});
  const SurfaceContext at(scene.mesh, scene.contours);
  const SmoothedBoundary s = trace_smoothed_boundary(at, scene.contours, {.texture_radius = 1.2});
  ASSERT_FALSE(s.failure) << s.failure->message;
  EXPECT_GT(test::scene_kappa(scene, contour_region(scene.mesh, s.boundary.final)), 0.95);
}

TEST(SmoothedBoundary, RunsAgainWithMoreSmoothingWhereTooLittleLeftTheTexture) {
  // Egg boxes 1.5 times as long as the disc's default r (8 mean edges, 0.098): so little
  // smoothing leaves the contour off the foot along part of it (measured: 5% without a step
  // across, 3% allowed); 1.5 times r and its smoothing find the foot.
  const TexturedDisc scene(0.06, 0.01, 0.12);
  const std::vector<Curve> contour{test::circle(0.5, 0.5, 0.45, 16)};
  const SurfaceContext at(scene.mesh);
  const SmoothedBoundary once = trace_smoothed_boundary(at, contour, {}, {.retries = 0});
  ASSERT_TRUE(once.failure);
  EXPECT_TRUE(once.retries.empty());
  const SmoothedBoundary s = trace_smoothed_boundary(at, contour, {});
  ASSERT_FALSE(s.failure) << s.failure->message;
  ASSERT_EQ(s.retries.size(), 1u);
  EXPECT_DOUBLE_EQ(s.retries[0].radius, once.radius);
  EXPECT_EQ(s.retries[0].failure.reason, once.failure->reason);
  EXPECT_DOUBLE_EQ(s.radius, 1.5 * once.radius);
  EXPECT_EQ(s.smoothing_iterations, default_smoothing_iterations(s.radius, at.edge));
  EXPECT_GT(s.smoothing_iterations, once.smoothing_iterations);
  const double foot = TexturedDisc::kRadius + TexturedDisc::kWall;
  double off = 0;
  for (const ClosestPoint& p : s.boundary.final[0].curve.snaxels) {
    off += std::abs(std::hypot(p.position.x() - 0.5, p.position.y() - 0.5) - foot);
  }
  EXPECT_LT(off / double(s.boundary.final[0].curve.size()), 0.0075);
  // An r the caller gives is the scale they chose: no retries.
  const SmoothedBoundary given =
      trace_smoothed_boundary(at, contour, {.texture_radius = once.radius});
  ASSERT_TRUE(given.failure);
  EXPECT_TRUE(given.retries.empty());
  // Where every run fails, the first run's failure, naming the larger r tried.
  const TexturedDisc flat(0, 0.01, 0.12);
  const SmoothedBoundary none = trace_smoothed_boundary(SurfaceContext(flat.mesh), contour, {});
  ASSERT_TRUE(none.failure);
  ASSERT_EQ(none.retries.size(), 2u);
  EXPECT_DOUBLE_EQ(none.retries[1].radius, 2.25 * none.radius);
  EXPECT_NE(none.failure->message.find("runs with more smoothing"), std::string::npos)
      << none.failure->message;
}

TEST(SmoothedBoundary, RefusesUnusableInput) {
  const TexturedDisc scene(0.06);
  const std::vector<Curve> contour{test::circle(0.5, 0.5, 0.45, 16)};
  const SurfaceContext at(scene.mesh);
  EXPECT_THROW(trace_smoothed_boundary(at, {}, {}), InvalidInput);
  EXPECT_THROW(trace_smoothed_boundary(at, contour, {.relief_height = -1}), InvalidInput);
  EXPECT_THROW(trace_smoothed_boundary(at, contour, {.texture_radius = -1}), InvalidInput);
  EXPECT_THROW(trace(scene.mesh, contour, {.smoothing_iterations = -2}), InvalidInput);
  EXPECT_THROW(trace(scene.mesh, {test::circle(0.5, 0.5, 0.45, 2)}), InvalidInput);
  EXPECT_THROW(trace(scene.mesh, contour, {.retries = -1}), InvalidInput);
  EXPECT_THROW(trace(scene.mesh, contour, {.retry_growth = 1}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
