#include "reliefseg/texture/texture_features.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/kd_tree.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/synth/primitives.h"
#include "reliefseg/synth/relief_scene.h"
#include "reliefseg/texture/neighbourhoods.h"
#include "test_support.h"

namespace reliefseg {
namespace {

TEST(FeatureIds, FollowThePapersTable) {
  for (int i = 0; i < kFeatureCount; ++i) EXPECT_EQ(FeatureId::from_index(i).index(), i);
  const FeatureId f69 = FeatureId::from_index(8 + 9 * 5);
  EXPECT_EQ(f69.name(), "F_69");
  EXPECT_EQ(f69.measure, Measure::CoEnergy);
  EXPECT_EQ(f69.property, LocalProperty::NormalDifference);
  EXPECT_EQ(f69.ball, 2);
  EXPECT_EQ(f69.description(), "2nd-order energy of normal difference, ball r");
  EXPECT_EQ(parse_features("all").size(), 81u);
  const auto some = parse_features("F_69,0,F_11,80");
  ASSERT_EQ(some.size(), 4u);
  EXPECT_EQ(some[0], f69);
  EXPECT_EQ(some[1], some[2]);
  EXPECT_EQ(some[3].name(), "F_99");
  EXPECT_THROW(parse_features("F_10"), InvalidInput);
  EXPECT_THROW(parse_features("81"), InvalidInput);
  EXPECT_THROW(parse_features(""), InvalidInput);
}

TEST(TextureFeatures, APlaneHasTheStatisticsOfOneValue) {
  // Every property is 0 everywhere: one histogram bin and one co-occurrence cell hold it all.
  const SurfaceMesh plane = make_plane({.nx = 30, .ny = 30, .jitter = 0.2});
  const FeatureMatrix f = texture_features(plane);
  ASSERT_EQ(f.values.rows(), Eigen::Index(plane.n_vertices()));
  ASSERT_EQ(f.values.cols(), 81);
  for (Eigen::Index r = 0; r < f.values.rows(); ++r) {
    for (int c = 0; c < 81; ++c) {
      const Measure m = f.features[std::size_t(c)].measure;
      const double expected =
          m == Measure::Energy || m == Measure::CoEnergy || m == Measure::Homogeneity ? 1.0 : 0.0;
      ASSERT_NEAR(f.values(r, c), expected, 1e-9) << f.features[std::size_t(c)].description();
    }
  }
}

TEST(TextureFeatures, SubsetsAreRowsAndColumnsOfTheWhole) {
  const ReliefScene scene = make_scene(find_scene("figure-pits"), {.vertices = 4000});
  const FeatureMatrix all = texture_features(scene.mesh, {.radius = scene.texture_radius});
  const std::vector<Vertex> some = {Vertex(5), Vertex(1234), Vertex(3000)};
  const std::vector<FeatureId> ids = parse_features("F_99,F_11,F_45");
  const FeatureMatrix part =
      texture_features(scene.mesh, {.radius = scene.texture_radius, .features = ids}, some);
  for (std::size_t r = 0; r < some.size(); ++r) {
    for (std::size_t c = 0; c < ids.size(); ++c) {
      EXPECT_DOUBLE_EQ(part.values(Eigen::Index(r), Eigen::Index(c)),
                       all.values(some[r].idx(), ids[c].index()));
    }
  }
  // Asking only for small balls gives the same values as part of the full computation.
  const FeatureMatrix small = texture_features(
      scene.mesh, {.radius = scene.texture_radius, .features = parse_features("F_21,F_54")});
  for (Vertex v : scene.mesh.vertices()) {
    ASSERT_DOUBLE_EQ(small.values(v.idx(), 0),
                     all.values(v.idx(), parse_features("F_21")[0].index()));
    ASSERT_DOUBLE_EQ(small.values(v.idx(), 1),
                     all.values(v.idx(), parse_features("F_54")[0].index()));
  }
}

TEST(TextureFeatures, InvariantToMotionAndToScaleWithTheRadius) {
  // r = 8 mean edge lengths: even the smallest ball holds enough vertices for a stable fit.
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 3000});
  const double r = 8 * scene.mean_edge_length;
  const FeatureMatrix base = texture_features(scene.mesh, {.radius = r});
  SurfaceMesh moved = scene.mesh;
  const Eigen::Affine3d motion =
      Eigen::Translation3d(3, -2, 7) * Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized());
  for (Vertex v : moved.vertices()) moved.position(v) = motion * moved.position(v);
  const FeatureMatrix turned = texture_features(moved, {.radius = r});
  SurfaceMesh scaled = scene.mesh;
  for (Vertex v : scaled.vertices()) scaled.position(v) *= 2.5;
  const FeatureMatrix bigger = texture_features(scaled, {.radius = 2.5 * r});
  for (int c = 0; c < 81; ++c) {
    const FeatureId f = FeatureId::from_index(c);
    // Lengths scale planarity by s and curvature by 1/s; normal difference and every
    // histogram or co-occurrence measure are dimensionless.
    double unit = 1;
    if (f.measure == Measure::Integral || f.measure == Measure::Mean ||
        f.measure == Measure::Variance) {
      const double s = f.property == LocalProperty::Planarity       ? 2.5
                       : f.property == LocalProperty::MeanCurvature ? 1 / 2.5
                                                                    : 1;
      unit = f.measure == Measure::Variance ? s * s : s;
    }
    // The co-occurrence displacement follows the bounding box's diagonal (paper 000 §4.1.2),
    // which a rotation changes: second-order measures are compared under scaling only.
    const bool second_order = int(f.measure) >= int(Measure::CoEnergy);
    for (Vertex v : scene.mesh.vertices()) {
      const double x = base.values(v.idx(), c);
      if (!second_order) {
        ASSERT_NEAR(turned.values(v.idx(), c), x, 1e-6 * (1 + std::abs(x))) << f.description();
      }
      ASSERT_NEAR(bigger.values(v.idx(), c), unit * x, 1e-7 * (1 + std::abs(unit * x)))
          << f.description();
    }
  }
}

TEST(TextureFeatures, APartNotConnectedToAVertexDoesNotChangeItsFeatures) {
  // The bins, the co-occurrence direction and the default r came from the whole mesh: a copy
  // of the bird 150 mm away turned the diagonal and changed 36 of the 81 features of the
  // original; a coarse plate beside it changes the mean edge length, and with it r.
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 3000});
  const SurfaceMesh plate = make_plane({.nx = 10, .ny = 10, .width = 100, .height = 100});
  std::vector<Vertex> original;
  for (Vertex v : scene.mesh.vertices()) original.push_back(v);
  const FeatureMatrix alone = texture_features(scene.mesh, {}, original);
  for (const SurfaceMesh* part : {&scene.mesh, &plate}) {
    const SurfaceMesh two = test::with_distant_part(scene.mesh, *part, Vec3(150, 0, 0));
    const FeatureMatrix together = texture_features(two, {}, original);
    EXPECT_EQ(together.radius, alone.radius);
    for (int c = 0; c < kFeatureCount; ++c) {
      for (std::size_t v = 0; v < original.size(); ++v) {
        ASSERT_EQ(together.values(Eigen::Index(v), c), alone.values(Eigen::Index(v), c))
            << FeatureId::from_index(c).name();
      }
    }
  }
}

TEST(TextureFeatures, ReliefAndBackgroundDifferInTheStrongFeatures) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  const std::vector<FeatureId> strong = parse_features("F_69,F_99");  // the paper's best
  const FeatureMatrix f =
      texture_features(scene.mesh, {.radius = scene.texture_radius, .features = strong});
  std::vector<Vec3> boundary_points;
  for (const Curve& c : scene.boundary)
    boundary_points.insert(boundary_points.end(), c.points.begin(), c.points.end());
  const VertexKdTree boundary(boundary_points);
  for (int c = 0; c < 2; ++c) {
    // The best single threshold separates the classes with a balanced accuracy above 90%.
    // Vertices whose largest ball lies within one class.
    std::vector<std::pair<double, int>> values;
    std::size_t relief = 0;
    for (Vertex v : scene.mesh.vertices()) {
      if (boundary.nearest(scene.mesh.position(v)).distance < scene.texture_radius) continue;
      values.emplace_back(f.values(v.idx(), c), scene.labels[v.idx()]);
      relief += scene.labels[v.idx()];
    }
    std::sort(values.begin(), values.end());
    const double background = double(values.size() - relief);
    double best = 0, below_relief = 0, below_background = 0;
    for (const auto& [x, label] : values) {
      (label ? below_relief : below_background) += 1;
      const double low =
          0.5 * (below_background / background + (relief - below_relief) / double(relief));
      best = std::max({best, low, 1 - low});
    }
    RecordProperty(strong[std::size_t(c)].name() + "_balanced_accuracy", std::to_string(best));
    EXPECT_GT(best, 0.9) << strong[std::size_t(c)].description();
  }
}

TEST(TextureFeatures, EuclideanBallsHoldTheGeodesicOnes) {
  const SurfaceMesh sphere = make_sphere(4);
  BallCollector geodesic(sphere, Neighbourhood::Geodesic, 0.3),
      euclidean(sphere, Neighbourhood::Euclidean, 0.3);
  for (Vertex v : {Vertex(0), Vertex(77), Vertex(2000)}) {
    geodesic.collect(std::array{v});
    euclidean.collect(std::array{v});
    const std::vector<Vertex> g = geodesic.balls()[0].vertices;
    const Balls& e = euclidean.balls()[0];
    EXPECT_EQ(e.vertices.front(), v);
    for (Vertex w : g)
      EXPECT_NE(std::find(e.vertices.begin(), e.vertices.end(), w), e.vertices.end());
    EXPECT_LE(e.end[0], e.end[1]);
    EXPECT_LE(e.end[1], e.end[2]);
    // The moments of the Euclidean balls are those of their lists.
    VertexData<double> z(sphere);
    for (Vertex w : sphere.vertices()) z[w] = sphere.position(w).z();
    std::array<BallCollector::Moments, 1> m;
    euclidean.moments(z, true, m);
    for (int k = 0; k < 3; ++k) {
      BallMoments expected;
      for (Vertex w : e.ball(k)) expected.add(z[w]);
      EXPECT_EQ(m[0][std::size_t(k)].count, expected.count);
      EXPECT_DOUBLE_EQ(m[0][std::size_t(k)].mean(), expected.mean());
      EXPECT_DOUBLE_EQ(m[0][std::size_t(k)].variance(), expected.variance());
    }
  }
}

TEST(TextureFeatures, BatchedBallsAreEachVertexsDijkstraBalls) {
  const SurfaceMesh plane = make_plane({.nx = 30, .ny = 30, .jitter = 0.3});
  const double radius = 6 * mean_edge_length(plane);
  std::vector<Vertex> all;
  for (Vertex v : plane.vertices()) all.push_back(v);
  all.push_back(Vertex(17));  // asked for twice
  const std::vector<std::vector<std::size_t>> batches = nearby_batches(plane, all);
  std::vector<int> seen(all.size(), 0);
  BallCollector collector(plane, Neighbourhood::Geodesic, radius);
  BoundedDijkstra dijkstra(plane);
  VertexData<double> height(plane);
  for (Vertex v : plane.vertices()) height[v] = std::sin(3 * plane.position(v).x()) + 2;
  for (const std::vector<std::size_t>& batch : batches) {
    ASSERT_GE(batch.size(), 1U);
    ASSERT_LE(batch.size(), std::size_t(BallCollector::kBatch));
    std::vector<Vertex> centres;
    for (std::size_t i : batch) ++seen[i], centres.push_back(all[i]);
    collector.collect(centres);
    const std::span<const Balls> balls = collector.balls();
    ASSERT_EQ(balls.size(), batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const Balls& b = balls[i];
      EXPECT_EQ(b.vertices.front(), centres[i]);
      // Each ring holds exactly the vertices whose Dijkstra distance falls in it.
      std::array<std::vector<Index>, 3> expected, got;
      for (const Reached& r : dijkstra.run(std::array{centres[i]}, radius)) {
        const int k = r.distance <= 0.25 * radius ? 0 : r.distance <= 0.5 * radius ? 1 : 2;
        expected[std::size_t(k)].push_back(r.vertex.idx());
      }
      for (std::size_t j = 0; j < b.vertices.size(); ++j)
        got[j < b.end[0] ? 0 : j < b.end[1] ? 1 : 2].push_back(b.vertices[j].idx());
      for (int k = 0; k < 3; ++k) {
        std::sort(expected[std::size_t(k)].begin(), expected[std::size_t(k)].end());
        std::sort(got[std::size_t(k)].begin(), got[std::size_t(k)].end());
        EXPECT_EQ(got[std::size_t(k)], expected[std::size_t(k)]) << "ring " << k;
      }
    }
    // The moments summed from the traversal are those of the lists (up to the order of the
    // sums); without squares the counts and sums are the same.
    for (const bool squares : {true, false}) {
      std::array<BallCollector::Moments, BallCollector::kBatch> moments;
      collector.moments(height, squares, moments);
      for (std::size_t i = 0; i < batch.size(); ++i) {
        for (std::size_t k = 0; k < 3; ++k) {
          BallMoments expected;
          for (Vertex w : balls[i].ball(int(k))) expected.add(height[w]);
          EXPECT_EQ(moments[i][k].count, expected.count);
          EXPECT_NEAR(moments[i][k].sum, expected.sum, 1e-12);
          if (squares) {
            EXPECT_NEAR(moments[i][k].sum_sq, expected.sum_sq, 1e-12);
          }
        }
      }
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
  // Batches are nearly full and compact: most hold kBatch vertices.
  EXPECT_LT(batches.size(), all.size() / 5);
}

TEST(TextureFeatures, RefusesBadOptions) {
  const SurfaceMesh plane = make_plane({.nx = 4, .ny = 4});
  EXPECT_THROW(texture_features(plane, {.radius = -1}), InvalidInput);
  EXPECT_THROW(texture_features(plane, {.bins = 1}), InvalidInput);
  EXPECT_THROW(texture_features(plane, {}, std::array{Vertex(999)}), InvalidInput);
  // Radii whose balls cannot be measured are refused before any ball is collected (they were
  // thrown from inside the parallel traversal, which ended the program).
  EXPECT_THROW(texture_features(plane, {.radius = 1e-170}), InvalidInput);
  EXPECT_THROW(texture_features(plane, {.radius = 1e160}), InvalidInput);
  SurfaceMesh point = plane;  // every vertex in one place: the default radius is 0
  for (Vertex v : point.vertices()) point.position(v) = Vec3::Zero();
  EXPECT_THROW(texture_features(point), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
