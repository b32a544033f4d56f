#include "reliefseg/relief/relief_height.h"

#include <gtest/gtest.h>

#include <numbers>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

/// A plane with a step of height `h` for x > 0.5 (a 0.05-wide ramp), labelled by the step,
/// and a texture of ridges z = a sin(2 pi y / 0.1) on the background.
struct StepScene {
  SurfaceMesh mesh = make_plane({.nx = 80, .ny = 80, .jitter = 0.3});
  std::vector<int> labels;
  explicit StepScene(double h, double a = 0) {
    for (Vertex v : mesh.vertices()) {
      Vec3& p = mesh.position(v);
      p.z() = h * std::clamp((p.x() - 0.5) / 0.05, 0.0, 1.0);
      if (p.x() < 0.5) p.z() += a * std::sin(2 * std::numbers::pi * p.y() / 0.1);
      labels.push_back(p.x() > 0.5);
    }
  }
};

std::vector<Contour> line_at(const SurfaceMesh& mesh, double x) {
  const ClosestPointQuery surface(mesh);
  SnakeCurve snake{.closed = false};
  for (int k = 1; k < 10; ++k) snake.snaxels.push_back(surface.closest(Vec3(x, 0.1 * k, 0)));
  return {{snake, SnakeSide::Right}};
}

TEST(ReliefHeight, MeasuresTheStepOfARaisedOrEngravedRelief) {
  for (double h : {0.1, -0.05}) {
    const StepScene scene(h);
    const SurfaceContext at(scene.mesh);
    const ReliefStep step = estimate_relief_step(at, line_at(scene.mesh, 0.45), scene.labels, 0.25);
    EXPECT_NEAR(step.height, h, 0.05 * std::abs(h)) << h;
    EXPECT_LT(step.texture, 0.02 * std::abs(h)) << h;  // a flat background
  }
}

TEST(ReliefHeight, MeasuresTheTopBeyondAHaloOfFalseRelief) {
  // Labels relief from x = 0.4, a halo 0.1 wide before the step, its pits a little below the
  // background: most relief-labelled vertices near the snake lie below the plane, yet the
  // step is raised.
  StepScene scene(0.1);
  for (Vertex v : scene.mesh.vertices()) {
    Vec3& p = scene.mesh.position(v);
    if (p.x() > 0.4 && p.x() < 0.5) p.z() = -0.005;
    scene.labels[v.idx()] = p.x() > 0.4;
  }
  const SurfaceContext at(scene.mesh);
  const ReliefStep step = estimate_relief_step(at, line_at(scene.mesh, 0.35), scene.labels, 0.3);
  // Measured 0.074 (the ball reaches little of the top); the median's sign called this an
  // engraving and gave the pits' -0.005.
  EXPECT_GT(step.height, 0.05);
}

TEST(ReliefHeight, MeasuresTheBackgroundTexture) {
  // Ridges of amplitude a: the background's offsets spread over about 2 a.
  const double a = 0.01;
  const StepScene scene(0.1, a);
  const SurfaceContext at(scene.mesh);
  const ReliefStep step = estimate_relief_step(at, line_at(scene.mesh, 0.45), scene.labels, 0.25);
  EXPECT_NEAR(step.height, 0.1, 0.01);
  EXPECT_NEAR(step.texture, 2 * a, 0.2 * a);
}

TEST(ReliefHeight, MeasuresTheTextureOverACurvedBaseNotItsSagitta) {
  // The step scene on a base curving up as (x - 0.45)^2 (a radius of curvature of 0.5),
  // untextured: over a ball of radius 0.25 the background's heights over its plane spread by
  // 0.018 (the parabola less its chord), over its quadric by nothing.
  StepScene scene(0.1);
  for (Vertex v : scene.mesh.vertices()) {
    Vec3& p = scene.mesh.position(v);
    p.z() += (p.x() - 0.45) * (p.x() - 0.45);
  }
  const SurfaceContext at(scene.mesh);
  const ReliefStep step = estimate_relief_step(at, line_at(scene.mesh, 0.45), scene.labels, 0.25);
  EXPECT_LT(step.texture, 0.002);
  EXPECT_GT(step.height, 0.08);
}

TEST(ReliefHeight, SaysHowMuchOfTheContourSeesNoStep) {
  // The step only below y = 0.5; above it the surface is flat, though labelled as before: a
  // contour along x = 0.45 has the relief's step beside it on its lower half only.
  StepScene scene(0.1);
  for (Vertex v : scene.mesh.vertices()) {
    Vec3& p = scene.mesh.position(v);
    if (p.y() > 0.5) p.z() = 0;
  }
  const SurfaceContext at(scene.mesh);
  const ReliefStep along = estimate_relief_step(at, line_at(scene.mesh, 0.45), scene.labels, 0.1);
  EXPECT_GT(along.weak, 0.3);
  EXPECT_LT(along.weak, 0.7);
  const std::optional<Failure> failure = check_step_along(along, 0.03);
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->reason, FailureReason::StepMissing);
  // The step all along: nothing missing.
  const StepScene clean(0.1);
  const ReliefStep all = estimate_relief_step(SurfaceContext(clean.mesh), line_at(clean.mesh, 0.45),
                                              clean.labels, 0.1);
  EXPECT_EQ(all.weak, 0);
  EXPECT_FALSE(check_step_along(all, 0.03));
}

TEST(ReliefHeight, RefusesASnakeThatSeesOneClass) {
  const StepScene scene(0.1);
  const SurfaceContext at(scene.mesh);
  EXPECT_THROW(estimate_relief_step(at, line_at(scene.mesh, 0.1), scene.labels, 0.1), InvalidInput);
  EXPECT_THROW(estimate_relief_step(at, line_at(scene.mesh, 0.45), scene.labels, 0), InvalidInput);
  EXPECT_THROW(estimate_relief_step(at, line_at(scene.mesh, 0.45), std::vector<int>{1, 0}, 0.1),
               InvalidInput);
}

}  // namespace
}  // namespace reliefseg
