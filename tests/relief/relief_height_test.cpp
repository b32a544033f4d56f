#include "reliefseg/relief/relief_height.h"

#include <gtest/gtest.h>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

/// A plane with a step of height `h` for x > 0.5 (a 0.05-wide ramp), labelled by the step.
struct StepScene {
  SurfaceMesh mesh = make_plane({.nx = 60, .ny = 60, .jitter = 0.3});
  std::vector<int> labels;
  explicit StepScene(double h) {
    for (Vertex v : mesh.vertices()) {
      Vec3& p = mesh.position(v);
      p.z() = h * std::clamp((p.x() - 0.5) / 0.05, 0.0, 1.0);
      labels.push_back(p.x() > 0.5);
    }
  }
};

SnakeCurve line_at(const SurfaceMesh& mesh, double x) {
  const ClosestPointQuery surface(mesh);
  SnakeCurve snake{.closed = false};
  for (int k = 1; k < 10; ++k) snake.snaxels.push_back(surface.closest(Vec3(x, 0.1 * k, 0)));
  return snake;
}

TEST(ReliefHeight, MeasuresTheStepOfARaisedOrEngravedRelief) {
  for (double h : {0.1, -0.05}) {
    const StepScene scene(h);
    const VertexData<Vec3> normals = vertex_normals(scene.mesh);
    const double estimate =
        estimate_relief_height(line_at(scene.mesh, 0.45), scene.mesh, scene.labels, normals, 0.25);
    EXPECT_NEAR(estimate, h, 0.05 * std::abs(h)) << h;
  }
}

TEST(ReliefHeight, RefusesASnakeThatSeesOneClass) {
  const StepScene scene(0.1);
  const VertexData<Vec3> normals = vertex_normals(scene.mesh);
  EXPECT_THROW(
      estimate_relief_height(line_at(scene.mesh, 0.1), scene.mesh, scene.labels, normals, 0.1),
      InvalidInput);
  EXPECT_THROW(
      estimate_relief_height(line_at(scene.mesh, 0.45), scene.mesh, scene.labels, normals, 0),
      InvalidInput);
  EXPECT_THROW(estimate_relief_height(line_at(scene.mesh, 0.45), scene.mesh, std::vector<int>{1, 0},
                                      normals, 0.1),
               InvalidInput);
}

}  // namespace
}  // namespace reliefseg
