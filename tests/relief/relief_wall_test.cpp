#include "reliefseg/relief/relief_wall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

double rise(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

/// A plane (mean edge length about 0.01) with a disc of height h about (0.5, 0.5), its
/// smoothstep wall rising from the foot at radius 0.28 to the top at 0.25 (engraved for h < 0),
/// and, unless `ridge` is false, a texture ridge of height 0.24 h beside it, radii 0.28-0.34
/// over angles +-0.4 rad (a row of the texture's bumps, as the classifier's halo wraps them).
struct DiscAndBump {
  static constexpr double kFoot = 0.28, kWall = 0.03, kRidge = 0.06, kAngle = 0.4;
  SurfaceMesh mesh;
  explicit DiscAndBump(double h, bool ridge = true)
      : mesh(make_plane({.nx = 100, .ny = 100, .jitter = 0.3})) {
    for (Vertex v : mesh.vertices()) {
      Vec3& p = mesh.position(v);
      const double r = std::hypot(p.x() - 0.5, p.y() - 0.5);
      const double a = std::abs(std::atan2(p.y() - 0.5, p.x() - 0.5));
      const double across = 1 - std::abs(r - kFoot - kRidge / 2) / (kRidge / 2);
      p.z() = h * rise((kFoot - r) / kWall) +
              (ridge ? 0.24 * h * rise(across) * rise((kAngle - a) / 0.1) : 0);
    }
  }
};

/// A contour round the disc's foot, or round the disc and the ridge, `margin` beyond the
/// ridge, as the optimisation leaves a contour where the classifier's halo wrapped it.
std::vector<Contour> wall_contour(const SurfaceMesh& mesh, std::optional<double> margin) {
  const ClosestPointQuery surface(mesh);
  SnakeCurve snake;
  constexpr int kSnaxels = 180;
  for (int k = 0; k < kSnaxels; ++k) {
    const double a = 2 * std::numbers::pi * k / kSnaxels - std::numbers::pi;
    double r = DiscAndBump::kFoot;
    if (margin) {
      r += (DiscAndBump::kRidge + *margin) * rise((DiscAndBump::kAngle + 0.1 - std::abs(a)) / 0.1);
    }
    snake.snaxels.push_back(surface.closest(Vec3(0.5 + r * std::cos(a), 0.5 + r * std::sin(a), 0)));
  }
  return {{snake, SnakeSide::Enclosed}};
}

/// The distance from the disc's centre of the snaxel nearest the bump's axis (angle 0).
double radius_on_axis(const Contour& contour) {
  double best = std::numeric_limits<double>::infinity(), radius = 0;
  for (const ClosestPoint& s : contour.curve.snaxels) {
    const double x = s.position.x() - 0.5, y = s.position.y() - 0.5;
    if (x > 0 && std::abs(y) < best) best = std::abs(y), radius = std::hypot(x, y);
  }
  return radius;
}

/// The halo rule as the classification approach sets it (relief/classified_boundary.h).
constexpr double kHalo = 2;

TEST(ReliefWall, MovesSnaxelsAtATextureBumpsFootInToTheWall) {
  for (const double h : {0.05, -0.05}) {  // raised (and a bump), engraved (and a pit)
    const DiscAndBump scene(h);
    const SurfaceContext at(scene.mesh);
    const double edge = at.edge;
    // Round the bump's outer foot, as the optimisation leaves a contour there.
    const std::vector<Contour> wrapped = wall_contour(scene.mesh, edge);
    const WallMove wall = move_onto_walls(at, wrapped, std::abs(h), kHalo);
    EXPECT_EQ(wall.snaxels, 180u);
    EXPECT_GE(wall.off_wall, 10u) << h;
    EXPECT_GE(wall.moved, 3u) << h;
    ASSERT_EQ(wall.changed, std::vector<bool>{true});
    EXPECT_TRUE(wall.reports[0].converged) << h;  // the evolution onto the wall settled
    EXPECT_GT(wall.reports[0].iterations, 0) << h;
    // On the ridge's axis the contour is back at the foot, from 7 edge lengths beyond it.
    EXPECT_GT(radius_on_axis(wrapped[0]), DiscAndBump::kFoot + 6 * edge);
    EXPECT_NEAR(radius_on_axis(wall.contours[0]), DiscAndBump::kFoot, 2 * edge) << h;
  }
}

TEST(ReliefWall, SendsAContourOnAcrossAFlatHaloToo) {
  // No ridge: the contour bulges out over flat background, where the optimisation's
  // attraction did not reach; most of its snaxels there are on the wall (nothing in the way
  // rises) but reach it 7 edge lengths later than the others.
  const DiscAndBump scene(0.05, false);
  const SurfaceContext at(scene.mesh);
  const double edge = at.edge;
  const std::vector<Contour> bulged = wall_contour(scene.mesh, edge);
  const WallMove wall = move_onto_walls(at, bulged, 0.05, kHalo);
  EXPECT_LT(wall.off_wall, 10u);  // measured 4, on the bulge's flanks
  EXPECT_GE(wall.moved, 3u);
  EXPECT_NEAR(radius_on_axis(wall.contours[0]), DiscAndBump::kFoot, 2 * edge);
  // Not with a halo margin wider than the bulge.
  EXPECT_EQ(move_onto_walls(at, bulged, 0.05, 10).moved, 0u);
  // Nor with the rule off (as the smoothing approach has it).
  EXPECT_EQ(move_onto_walls(at, bulged, 0.05, 0).moved, 0u);
}

TEST(ReliefWall, LeavesContoursOnTheWallAsTheyAre) {
  const DiscAndBump plain(0.05, false);
  const SurfaceContext at(plain.mesh);
  const double edge = at.edge;
  const std::vector<Contour> at_foot = wall_contour(plain.mesh, std::nullopt);
  const WallMove wall = move_onto_walls(at, at_foot, 0.05, kHalo);
  EXPECT_EQ(wall.off_wall, 0u);
  EXPECT_EQ(wall.moved, 0u);
  EXPECT_EQ(wall.changed, std::vector<bool>{false});
  EXPECT_EQ(wall.contours[0].curve.size(), at_foot[0].curve.size());
  EXPECT_EQ(wall.reports[0].iterations, 0);  // it did not evolve
  // A reach of 0 turns it off, and one too short to find the wall behind the ridge moves
  // nothing either.
  const DiscAndBump scene(0.05);
  const SurfaceContext ridged(scene.mesh);
  const std::vector<Contour> wrapped = wall_contour(scene.mesh, edge);
  for (const double reach : {0.0, 1.0}) {
    EXPECT_EQ(move_onto_walls(ridged, wrapped, 0.05, kHalo, {.reach = reach}).moved, 0u) << reach;
  }
}

TEST(ReliefWall, RefusesBadArguments) {
  const DiscAndBump scene(0.05);
  const SurfaceContext at(scene.mesh);
  const std::vector<Contour> c = wall_contour(scene.mesh, std::nullopt);
  EXPECT_THROW(move_onto_walls(at, c, 0, kHalo), InvalidInput);
  EXPECT_THROW(move_onto_walls(at, c, 0.05, -1), InvalidInput);
  EXPECT_THROW(move_onto_walls(at, c, 0.05, kHalo, {.reach = -1}), InvalidInput);
  EXPECT_THROW(move_onto_walls(at, c, 0.05, kHalo, {.level = 0}), InvalidInput);
  std::vector<Contour> open = c;
  open[0].curve.closed = false;  // an open curve has no enclosed side
  EXPECT_THROW(move_onto_walls(at, open, 0.05, kHalo), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
