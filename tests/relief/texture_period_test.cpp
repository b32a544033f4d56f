#include "reliefseg/relief/texture_period.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/synth/primitives.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {
namespace {

/// A 60 mm plate of parallel sine grooves of `period` along x, `cells` quads a side, and the
/// vertices of three discs of `radius` on it as the background spots.
struct Grooves {
  SurfaceMesh mesh;
  std::vector<Vertex> spots;
};

Grooves grooves(double period, int cells, double radius) {
  Grooves g{.mesh =
                make_plane({.nx = cells, .ny = cells, .width = 60, .height = 60, .jitter = 0.3})};
  for (Vertex v : g.mesh.vertices()) {
    Vec3& p = g.mesh.position(v);
    p.z() = 0.3 * std::sin(2 * std::numbers::pi * p.x() / period) + 0.002 * p.x() * p.y();
    for (const Vec3& centre : {Vec3(15, 15, 0), Vec3(45, 20, 0), Vec3(30, 45, 0)}) {
      if ((p - centre).head<2>().norm() < radius) g.spots.push_back(v);
    }
  }
  return g;
}

TEST(TexturePeriod, FindsTheGroovesPeriodAtAnyResolution) {
  for (const double period : {3.0, 5.0}) {
    for (const int cells : {100, 300}) {  // 0.6 and 0.2 mm edges: 5-25 edges a period
      const Grooves g = grooves(period, cells, 1.5 * period);
      const TexturePeriod p = estimate_texture_period(g.mesh, g.spots);
      EXPECT_EQ(p.spots, 3u);
      EXPECT_TRUE(p.peaked);
      EXPECT_NEAR(p.period, period, 0.15 * period) << "cells " << cells;
    }
  }
}

TEST(TexturePeriod, SpotsTooSmallOrTooFewGiveNoPeriod) {
  const Grooves tiny = grooves(4.0, 100, 1.0);  // about 9 vertices a spot
  const TexturePeriod none = estimate_texture_period(tiny.mesh, tiny.spots);
  EXPECT_EQ(none.spots, 0u);
  EXPECT_EQ(none.period, 0);
  EXPECT_EQ(estimate_texture_period(tiny.mesh, {}).period, 0);
  EXPECT_THROW(estimate_texture_period(tiny.mesh, std::vector<Vertex>{Vertex(1u << 30)}),
               InvalidInput);
}

// The scenes' own spots (1.5 periods in radius), dimples, knurl, grooves and stochastic pits at
// two resolutions: within 15% of the period the generator used.
TEST(TexturePeriod, FindsTheScenesPeriods) {
  for (const char* name : {"bird-dimples", "letters-knurl", "band-grooves", "figure-pits"}) {
    for (const std::size_t n : {20000u, 60000u}) {
      const ReliefScene s = make_scene(find_scene(name), {.vertices = n});
      const double truth = find_scene(name).texture_period;
      const TexturePeriod p =
          estimate_texture_period(s.mesh, resolve_spots(s.mesh, s.spots).background);
      EXPECT_NEAR(p.period, truth, 0.15 * truth) << name << " at " << n;
    }
  }
}

// Without spots, on the background beside the scenes' closed contours (3 h out from their
// reliefs), at two resolutions: within 15% of the generator's period, and the same whichever
// point the contour starts at and whichever way it runs.
TEST(TexturePeriod, FindsTheScenesPeriodsBesideTheirContours) {
  for (const char* name : {"bird-dimples", "letters-knurl", "vase-bird"}) {
    for (const std::size_t n : {20000u, 60000u}) {
      const ReliefScene s = make_scene(find_scene(name), {.vertices = n});
      const double truth = find_scene(name).texture_period;
      const SurfaceContext at(s.mesh, s.contours);
      const TexturePeriod p = texture_period_beside(at, s.contours);
      EXPECT_NEAR(p.period, truth, 0.15 * truth) << name << " at " << n;
      EXPECT_GE(p.spot_diameter, 5 * p.period);
      std::vector<Curve> turned = s.contours;
      for (Curve& c : turned) {
        std::rotate(c.points.begin(), c.points.begin() + c.points.size() / 3, c.points.end());
        std::reverse(c.points.begin(), c.points.end());
      }
      EXPECT_NEAR(texture_period_beside(at, turned).period, p.period, 0.1 * p.period)
          << name << " at " << n;
    }
  }
}

// A band's open contours do not say which side is background before smoothing: no reading.
TEST(TexturePeriod, NoneBesideOpenContours) {
  const ReliefScene s = make_scene(find_scene("band-grooves"), {.vertices = 20000});
  ASSERT_FALSE(s.contours.empty());
  for (const Curve& c : s.contours) ASSERT_FALSE(c.closed);
  EXPECT_EQ(texture_period_beside(SurfaceContext(s.mesh, s.contours), s.contours).period, 0);
}

}  // namespace
}  // namespace reliefseg
