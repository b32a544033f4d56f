#include "reliefseg/synth/random_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/kd_tree.h"
#include "test_support.h"

namespace reliefseg {
namespace {

constexpr std::uint64_t kDraws = 40;

/// Seeds 1..kDraws at the benchmark's smaller size. Drawing them is most of the checks' time
/// (about 8.5 s here, at 1k vertices as at 14k: not the mesh), and ctest runs each test in a
/// process of its own, so one test checks them all.
std::vector<RandomScene> draws() {
  std::vector<RandomScene> result;
  for (std::uint64_t seed = 1; seed <= kDraws; ++seed) {
    result.push_back(make_random_scene({.seed = seed, .vertices = 14000}));
  }
  return result;
}

std::vector<Vec3> points_of(const std::vector<Curve>& curves) {
  std::vector<Vec3> points;
  for (const Curve& c : curves) points.insert(points.end(), c.points.begin(), c.points.end());
  return points;
}

/// Each draw is a valid scene: its truth, spots and contours are what the benchmark's runs get.
void check_valid(const std::vector<RandomScene>& drawn) {
  for (const RandomScene& r : drawn) {
    SCOPED_TRACE(r.spec.name + ": " + r.outline);
    const ReliefScene& scene = r.scene;
    const SurfaceMesh& mesh = scene.mesh;
    ASSERT_EQ(scene.labels.size(), mesh.n_vertices());
    const double share =
        double(std::count(scene.labels.begin(), scene.labels.end(), 1)) / double(mesh.n_vertices());
    EXPECT_GT(share, 0.02);
    EXPECT_LT(share, 0.5);
    // The true boundary: closed curves round each relief, or two open ones along a band.
    for (const Curve& c : scene.boundary) EXPECT_EQ(c.closed, r.reliefs > 0);
    if (r.reliefs == 0) {
      EXPECT_EQ(scene.boundary.size(), 2u);
    }
    EXPECT_GE(scene.boundary.size(), r.reliefs);
    // Spots: 2-5 a class, each in its class (resolve_spots takes the vertices within them).
    EXPECT_GE(scene.spots.relief.size(), 2u);
    EXPECT_LE(scene.spots.relief.size(), 5u);
    EXPECT_GE(scene.spots.background.size(), 2u);
    EXPECT_LE(scene.spots.background.size(), 5u);
    const SpotVertices spots = resolve_spots(mesh, scene.spots);
    for (Vertex v : spots.relief) ASSERT_EQ(scene.labels[v.idx()], 1);
    for (Vertex v : spots.background) ASSERT_EQ(scene.labels[v.idx()], 0);
    // Contours: one round each relief (plus one in each hole), on the background, at least a
    // quarter of h off the relief between their points too (checked on the parameter plane by
    // the generator; here at the points, on the surface).
    check_curves(ClosestPointQuery(mesh), scene.contours);
    EXPECT_EQ(scene.contours.size() - scene.hole_contours,
              r.reliefs == 0 ? 2u : std::size_t(r.reliefs));
    const VertexKdTree boundary(points_of(scene.boundary)), vertices(mesh);
    for (const Curve& c : scene.contours) {
      EXPECT_EQ(c.closed, r.reliefs > 0);
      EXPECT_GE(c.points.size(), r.spec.input.contour_points);
      for (const Vec3& p : c.points) {
        EXPECT_EQ(scene.labels[vertices.nearest(p).vertex.idx()], 0);
        EXPECT_GT(boundary.nearest(p).distance, 0.3 * scene.relief_height);
      }
    }
  }
}

TEST(RandomScene, AReliefOverMostOfThePatchStillGetsBackgroundSpots) {
  // Seed 53: a relief whose spots of the drawn radius (1.81 periods) find no room on the
  // background; they shrink until some fit, as the relief spots do.
  const RandomScene r = make_random_scene({.seed = 53, .vertices = 14000});
  const ReliefScene& scene = r.scene;
  ASSERT_EQ(scene.spots.background.size(), r.spec.input.background_spots);
  for (const Spot& spot : scene.spots.background) {
    EXPECT_LT(spot.radius, r.spec.input.spot_radius_periods * r.spec.texture_period);
  }
  const SpotVertices spots = resolve_spots(scene.mesh, scene.spots);
  EXPECT_GE(spots.background.size(), 10u);  // the classifier's least per class
  for (Vertex v : spots.background) ASSERT_EQ(scene.labels[v.idx()], 0);
}

/// The draws stay in the ranges docs/accuracy.md gives, and cover every kind.
void check_ranges(const std::vector<RandomScene>& drawn) {
  for (const RandomScene& r : drawn) {
    SCOPED_TRACE(r.spec.name);
    const SceneSpec& s = r.spec;
    const double h = s.step_height;
    EXPECT_GE(h, 1.5);
    EXPECT_LE(h, 3.0);
    EXPECT_GE(s.texture_period, std::max(0.5 * h, 2.0) - 1e-9);
    EXPECT_LE(s.texture_period, std::min(3 * h, 7.0) + 1e-9);
    EXPECT_GE(s.texture_depth, 0.1 * h);
    EXPECT_LE(s.texture_depth, h);
    EXPECT_GE(s.wall_slope_deg, 30);
    EXPECT_LE(s.wall_slope_deg, 85);
    EXPECT_GE(s.input.spot_radius_periods, 0.4);
    EXPECT_LE(s.input.spot_radius_periods, 2);
    EXPECT_GE(s.input.contour_offset_h, 1 - 1e-9);
    EXPECT_LE(s.input.contour_offset_h, 8);
    EXPECT_GE(s.input.contour_points, 8u);
    EXPECT_LE(s.input.contour_points, 64u);
    EXPECT_GE(r.options.noise, 0);
    EXPECT_LE(r.options.noise, 0.04);
    EXPECT_LE(r.reliefs, 3u);
  }
  // The first 40 draws already cover every texture, base and top, bands and several reliefs.
  std::set<TextureKind> textures;
  std::set<SceneBase> bases;
  std::set<ReliefTop> tops;
  std::set<std::size_t> reliefs;
  for (const RandomScene& r : drawn) {
    textures.insert(r.spec.texture), bases.insert(r.spec.base), tops.insert(r.spec.top);
    reliefs.insert(r.reliefs);
  }
  EXPECT_EQ(textures.size(), 8u);
  EXPECT_EQ(bases.size(), 4u);
  EXPECT_EQ(tops.size(), 3u);
  EXPECT_EQ(reliefs, (std::set<std::size_t>{0, 1, 2, 3}));
}

/// On a plane the truth is the outline, and the top stands h high.
void check_planes(const std::vector<RandomScene>& drawn) {
  std::size_t planes = 0;
  for (const RandomScene& r : drawn) {
    if (r.spec.base != SceneBase::Plane) continue;
    SCOPED_TRACE(r.spec.name);
    ++planes;
    const SceneSpec& s = r.spec;
    const double wall = s.step_height / std::tan(s.wall_slope_deg * M_PI / 180);
    const double slack = 5 * r.options.noise + 1e-9;
    for (Vertex v : r.scene.mesh.vertices()) {
      const Vec3& p = r.scene.mesh.position(v);
      const double d = s.outline(p.head<2>());
      ASSERT_EQ(r.scene.labels[v.idx()], d < 0 ? 1 : 0);
      if (d > 0) {  // the background: within the texture's depth of the plane
        EXPECT_LE(std::abs(p.z()), s.texture_depth + slack);
      } else if (d < -wall - 1) {  // the top: h, less engravings, plus bumps
        EXPECT_GE(p.z(), s.step_height - s.top_depth - slack);
        EXPECT_LE(p.z(), s.step_height + s.top_depth + slack);
      }
    }
  }
  EXPECT_GT(planes, 3u);
}

TEST(RandomScene, FortyDrawsAreValidScenesInTheDocumentedRanges) {
  const std::vector<RandomScene> drawn = draws();
  {
    SCOPED_TRACE("every draw is a valid scene");
    check_valid(drawn);
  }
  {
    SCOPED_TRACE("the draws stay in the documented ranges");
    check_ranges(drawn);
  }
  {
    SCOPED_TRACE("on a plane the truth is the outline and the top stands h high");
    check_planes(drawn);
  }
}

TEST(RandomScene, ASeedIsOneSceneAtAnyResolution) {
  const RandomScene a = make_random_scene({.seed = 7, .vertices = 4000});
  const RandomScene b = make_random_scene({.seed = 7, .vertices = 4000});
  const RandomScene c = make_random_scene({.seed = 7, .vertices = 9000});
  const RandomScene d = make_random_scene({.seed = 8, .vertices = 4000});
  EXPECT_EQ(a.scene.mesh.positions().raw(), b.scene.mesh.positions().raw());
  EXPECT_NE(a.scene.mesh.positions().raw(), d.scene.mesh.positions().raw());
  EXPECT_EQ(a.outline, c.outline);
  EXPECT_EQ(a.spec.step_height, c.spec.step_height);
  EXPECT_EQ(a.options.noise, c.options.noise);
  ASSERT_EQ(a.scene.contours.size(), c.scene.contours.size());
  for (std::size_t k = 0; k < a.scene.contours.size(); ++k) {
    EXPECT_EQ(a.scene.contours[k].points, c.scene.contours[k].points);
  }
  const Eigen::Vector2d probe(37.5, 21.25);
  EXPECT_EQ(a.spec.outline(probe), c.spec.outline(probe));
  EXPECT_NEAR(double(c.scene.mesh.n_vertices()), 9000, 150);
  // Without a vertex count the draw picks one, 10k-120k.
  const RandomScene drawn = make_random_scene({.seed = 7});
  EXPECT_GE(drawn.scene.mesh.n_vertices(), 9800u);
  EXPECT_LE(drawn.scene.mesh.n_vertices(), 121000u);
  EXPECT_THROW(make_random_scene({.seed = 7, .vertices = 10}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
