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

/// A circle about (0.5, 0.5) on the surface, its points snapped from height z, the relief on
/// `side` of it.
std::vector<Contour> circle_on(const SurfaceMesh& mesh, double radius, double z = 0,
                               SnakeSide side = SnakeSide::Enclosed) {
  const ClosestPointQuery surface(mesh);
  SnakeCurve snake;
  for (const Vec3& p : test::circle(0.5, 0.5, radius, 160).points) {
    snake.snaxels.push_back(surface.closest(p + Vec3(0, 0, z)));
  }
  return {{snake, side}};
}

double mean_radius(const Contour& contour) {
  double sum = 0;
  for (const ClosestPoint& s : contour.curve.snaxels) {
    sum += std::hypot(s.position.x() - 0.5, s.position.y() - 0.5);
  }
  return sum / double(contour.curve.size());
}

TEST(ReliefFoot, MovesAContourOnTheWallOutToTheFoot) {
  for (const double h : {0.05, -0.05}) {  // raised, engraved
    const Disc disc(h);
    const SurfaceContext at(disc.mesh);
    const double edge = at.edge;
    // Half an edge length up the wall, where the planarity peak puts it.
    const double t = 0.5 * edge / Disc::kWall;
    const std::vector<Contour> on_wall =
        circle_on(disc.mesh, Disc::kFoot - 0.5 * edge, h * t * t * (3 - 2 * t));
    const FootEstimate foot = estimate_foot(at, on_wall, std::abs(h));
    EXPECT_EQ(foot.profile_bins, 15u);
    // Measured 0.55 edge lengths either way.
    EXPECT_GT(foot.shift, 0.35 * edge) << h;
    EXPECT_LT(foot.shift, 0.65 * edge) << h;
    const std::vector<Contour> moved = move_across(at, on_wall, foot.shift);
    EXPECT_NEAR(mean_radius(moved[0]), Disc::kFoot, 0.15 * edge) << h;
    EXPECT_EQ(moved[0].side, SnakeSide::Enclosed);
  }
}

TEST(ReliefFoot, LeavesAContourAtOrBeyondTheFootWhereItIs) {
  const Disc disc(0.05);
  const SurfaceContext at(disc.mesh);
  const double edge = at.edge;
  for (const double beyond : {0.0, 1.0}) {
    const FootEstimate foot =
        estimate_foot(at, circle_on(disc.mesh, Disc::kFoot + beyond * edge), 0.05);
    EXPECT_LT(foot.onset, 0.15 * edge) << beyond;  // the fit finds the foot at or inside it
    EXPECT_LT(foot.shift, 0.15 * edge) << beyond;
  }
  // No wall at all: nothing rises, nothing moves.
  const Disc flat(0.0);
  const FootEstimate none =
      estimate_foot(SurfaceContext(flat.mesh), circle_on(flat.mesh, 0.25), 0.05);
  EXPECT_EQ(none.shift, 0.0);
  // max_shift = 0 turns it off, and caps it otherwise.
  const std::vector<Contour> on_wall = circle_on(disc.mesh, Disc::kFoot - 0.5 * edge);
  EXPECT_EQ(estimate_foot(at, on_wall, 0.05, {.max_shift = 0}).shift, 0.0);
  EXPECT_NEAR(estimate_foot(at, on_wall, 0.05, {.max_shift = 0.2}).shift, 0.2 * edge, 1e-12);
}

TEST(ReliefFoot, MovesAwayFromTheContoursSideAndStaysSimple) {
  const SurfaceMesh mesh = make_plane(kPlane);
  const SurfaceContext at(mesh);
  // Round a relief the contour grows; in a hole it shrinks.
  EXPECT_NEAR(mean_radius(move_across(at, circle_on(mesh, 0.2), 0.01)[0]), 0.21, 0.001);
  EXPECT_NEAR(mean_radius(move_across(at, circle_on(mesh, 0.2, 0, SnakeSide::Outside), 0.01)[0]),
              0.19, 0.001);
  // A hole tighter than the move shrinks by at most half its radius, so it cannot turn
  // inside out.
  const std::vector<Contour> shrunk =
      move_across(at, circle_on(mesh, 0.02, 0, SnakeSide::Outside), 0.05);
  EXPECT_GT(mean_radius(shrunk[0]), 0.009);
  EXPECT_LT(mean_radius(shrunk[0]), 0.011);
}

TEST(ReliefFoot, RefusesBadArguments) {
  const Disc disc(0.05);
  const SurfaceContext at(disc.mesh);
  const std::vector<Contour> c = circle_on(disc.mesh, 0.27);
  EXPECT_THROW(estimate_foot(at, c, 0.0), InvalidInput);
  EXPECT_THROW(estimate_foot(at, c, 0.05, {.inner = -1}), InvalidInput);
  EXPECT_THROW(move_across(at, c, -0.01), InvalidInput);
  // An open curve has no enclosed side.
  std::vector<Contour> open = c;
  open[0].curve.closed = false;
  EXPECT_THROW(move_across(at, open, 0.01), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
