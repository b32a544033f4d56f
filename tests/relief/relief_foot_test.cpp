#include "reliefseg/relief/relief_foot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"
#include "snake/snake_test_support.h"

namespace reliefseg {
namespace {

/// A plane (mean edge length about 0.01) with a disc of height h about (0.5, 0.5) whose
/// smoothstep wall rises from the foot at radius 0.28 to the top at 0.25: raised for h > 0,
/// engraved for h < 0.
constexpr PlaneOptions kPlane{.nx = 100, .ny = 100, .jitter = 0.3};

struct Disc {
  static constexpr double kFoot = 0.28, kWall = 0.03;
  SurfaceMesh mesh;
  explicit Disc(double h) : mesh(make_plane(kPlane)) {
    for (Vertex v : mesh.vertices()) {
      Vec3& p = mesh.position(v);
      const double t = std::clamp((kFoot - std::hypot(p.x() - 0.5, p.y() - 0.5)) / kWall, 0.0, 1.0);
      p.z() = h * t * t * (3 - 2 * t);
    }
  }
};

/// A circle about (0.5, 0.5) on the surface, its points snapped from height z.
std::vector<SnakeCurve> circle_on(const SurfaceMesh& mesh, double radius, double z = 0) {
  const ClosestPointQuery surface(mesh);
  SnakeCurve snake;
  for (const Vec3& p : test::circle(0.5, 0.5, radius, 160).points) {
    snake.snaxels.push_back(surface.closest(p + Vec3(0, 0, z)));
  }
  return {snake};
}

double mean_radius(const SnakeCurve& snake) {
  double sum = 0;
  for (const ClosestPoint& s : snake.snaxels) {
    sum += std::hypot(s.position.x() - 0.5, s.position.y() - 0.5);
  }
  return sum / double(snake.size());
}

constexpr SnakeSide kEnclosed[] = {SnakeSide::Enclosed};

TEST(ReliefFoot, MovesAContourOnTheWallOutToTheFoot) {
  for (const double h : {0.05, -0.05}) {  // raised, engraved
    const Disc disc(h);
    const VertexData<Vec3> normals = vertex_normals(disc.mesh);
    const double edge = mean_edge_length(disc.mesh);
    // Half an edge length up the wall, where the planarity peak puts it.
    const double t = 0.5 * edge / Disc::kWall;
    const std::vector<SnakeCurve> on_wall =
        circle_on(disc.mesh, Disc::kFoot - 0.5 * edge, h * t * t * (3 - 2 * t));
    const FootEstimate foot = estimate_foot(disc.mesh, normals, on_wall, kEnclosed, std::abs(h));
    EXPECT_EQ(foot.profile_bins, 15u);
    // Measured 0.55 edge lengths either way.
    EXPECT_GT(foot.shift, 0.35 * edge) << h;
    EXPECT_LT(foot.shift, 0.65 * edge) << h;
    const ClosestPointQuery surface(disc.mesh);
    const std::vector<SnakeCurve> moved =
        move_across(disc.mesh, surface, normals, on_wall, kEnclosed, foot.shift, edge);
    EXPECT_NEAR(mean_radius(moved[0]), Disc::kFoot, 0.15 * edge) << h;
  }
}

TEST(ReliefFoot, LeavesAContourAtOrBeyondTheFootWhereItIs) {
  const Disc disc(0.05);
  const VertexData<Vec3> normals = vertex_normals(disc.mesh);
  const double edge = mean_edge_length(disc.mesh);
  for (const double beyond : {0.0, 1.0}) {
    const FootEstimate foot = estimate_foot(
        disc.mesh, normals, circle_on(disc.mesh, Disc::kFoot + beyond * edge), kEnclosed, 0.05);
    EXPECT_LT(foot.onset, 0.15 * edge) << beyond;  // the fit finds the foot at or inside it
    EXPECT_LT(foot.shift, 0.15 * edge) << beyond;
  }
  // No wall at all: nothing rises, nothing moves.
  const Disc flat(0.0);
  const FootEstimate none = estimate_foot(flat.mesh, vertex_normals(flat.mesh),
                                          circle_on(flat.mesh, 0.25), kEnclosed, 0.05);
  EXPECT_EQ(none.shift, 0.0);
  // max_shift = 0 turns it off, and caps it otherwise.
  const std::vector<SnakeCurve> on_wall = circle_on(disc.mesh, Disc::kFoot - 0.5 * edge);
  EXPECT_EQ(estimate_foot(disc.mesh, normals, on_wall, kEnclosed, 0.05, {.max_shift = 0}).shift,
            0.0);
  EXPECT_NEAR(estimate_foot(disc.mesh, normals, on_wall, kEnclosed, 0.05, {.max_shift = 0.2}).shift,
              0.2 * edge, 1e-12);
}

TEST(ReliefFoot, MovesAwayFromTheSideTheSnakeMovedIntoAndStaysSimple) {
  const SurfaceMesh mesh = make_plane(kPlane);
  const ClosestPointQuery surface(mesh);
  const VertexData<Vec3> normals = vertex_normals(mesh);
  const double edge = mean_edge_length(mesh);
  // Round a relief the contour grows; in a hole it shrinks.
  const std::vector<SnakeCurve> ring = circle_on(mesh, 0.2);
  EXPECT_NEAR(mean_radius(move_across(mesh, surface, normals, ring, kEnclosed, 0.01, edge)[0]),
              0.21, 0.001);
  const SnakeSide outside[] = {SnakeSide::Outside};
  EXPECT_NEAR(mean_radius(move_across(mesh, surface, normals, ring, outside, 0.01, edge)[0]), 0.19,
              0.001);
  // A hole tighter than the move shrinks by at most half its radius, so it cannot turn
  // inside out.
  const std::vector<SnakeCurve> small = circle_on(mesh, 0.02);
  const std::vector<SnakeCurve> shrunk =
      move_across(mesh, surface, normals, small, outside, 0.05, 0.005);
  EXPECT_GT(mean_radius(shrunk[0]), 0.009);
  EXPECT_LT(mean_radius(shrunk[0]), 0.011);
}

TEST(ReliefFoot, RefusesBadArguments) {
  const Disc disc(0.05);
  const VertexData<Vec3> normals = vertex_normals(disc.mesh);
  const std::vector<SnakeCurve> c = circle_on(disc.mesh, 0.27);
  EXPECT_THROW(estimate_foot(disc.mesh, normals, c, kEnclosed, 0.0), InvalidInput);
  EXPECT_THROW(estimate_foot(disc.mesh, normals, c, kEnclosed, 0.05, {.inner = -1}), InvalidInput);
  const ClosestPointQuery surface(disc.mesh);
  EXPECT_THROW(move_across(disc.mesh, surface, normals, c, kEnclosed, -0.01, 0.01), InvalidInput);
  EXPECT_THROW(move_across(disc.mesh, surface, normals, c, kEnclosed, 0.01, 0.0), InvalidInput);
  EXPECT_THROW(move_across(disc.mesh, surface, normals, c, {}, 0.01, 0.01), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
