#include "reliefseg/synth/relief_scene.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/kd_tree.h"
#include "test_support.h"

namespace reliefseg {
namespace {

double median(std::vector<double> x) {
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}

/// Height of every vertex above a background surface fitted to the background vertices: a
/// plane z = ax + by + c, or for cylinder and vase a surface of revolution about y with the
/// radius a quartic in y.
std::vector<double> heights_above_fitted_background(const ReliefScene& scene, SceneBase base) {
  const SurfaceMesh& mesh = scene.mesh;
  auto features = [&](const Vec3& p) {
    Eigen::VectorXd f(base == SceneBase::Plane ? 3 : 5);
    if (base == SceneBase::Plane) {
      f << p.x(), p.y(), 1;
    } else {
      const double y = p.y() / 70;
      f << 1, y, y * y, y * y * y, y * y * y * y;
    }
    return f;
  };
  auto value = [&](const Vec3& p) {
    return base == SceneBase::Plane ? p.z() : std::hypot(p.x(), p.z());
  };
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> targets;
  for (Vertex v : mesh.vertices()) {
    if (scene.labels[v.idx()]) continue;
    rows.push_back(features(mesh.position(v)));
    targets.push_back(value(mesh.position(v)));
  }
  Eigen::MatrixXd A(rows.size(), rows[0].size());
  Eigen::VectorXd b(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    A.row(Eigen::Index(i)) = rows[i], b[Eigen::Index(i)] = targets[i];
  const Eigen::VectorXd coefficients = A.colPivHouseholderQr().solve(b);
  std::vector<double> heights;
  for (Vertex v : mesh.vertices()) {
    heights.push_back(value(mesh.position(v)) - features(mesh.position(v)).dot(coefficients));
  }
  return heights;
}

class Scenes : public ::testing::TestWithParam<std::string> {};

TEST_P(Scenes, GroundTruthMatchesTheGeometry) {
  const SceneSpec& spec = find_scene(GetParam());
  const ReliefScene scene = make_scene(spec, {.vertices = 20000, .seed = 3});
  const SurfaceMesh& mesh = scene.mesh;
  test::expect_valid_connectivity(mesh);
  ASSERT_EQ(scene.labels.size(), mesh.n_vertices());
  const double relief =
      double(std::count(scene.labels.begin(), scene.labels.end(), 1)) / double(mesh.n_vertices());
  EXPECT_GT(relief, 0.03);
  EXPECT_LT(relief, 0.4);

  // Relief vertices well away from the true boundary stand h above the fitted background.
  std::vector<Vec3> boundary_points;
  for (const Curve& c : scene.boundary)
    boundary_points.insert(boundary_points.end(), c.points.begin(), c.points.end());
  const std::vector<double> heights = heights_above_fitted_background(scene, spec.base);
  std::vector<double> top, background;
  const VertexKdTree boundary_tree(boundary_points);
  const double wall = spec.step_height / std::tan(spec.wall_slope_deg * M_PI / 180);
  for (Vertex v : mesh.vertices()) {
    const double to_boundary = boundary_tree.nearest(mesh.position(v)).distance;
    if (scene.labels[v.idx()] && to_boundary > wall + 1.0) top.push_back(heights[v.idx()]);
    if (!scene.labels[v.idx()]) background.push_back(heights[v.idx()]);
  }
  ASSERT_GT(top.size(), 50u);
  const double tolerance = 0.5 * spec.texture_depth + (spec.base == SceneBase::Vase ? 0.3 : 0.1);
  EXPECT_NEAR(median(top), scene.relief_height, tolerance);
  EXPECT_NEAR(median(background), 0, 0.5 * spec.texture_depth);

  // The true boundary runs between relief and background vertices (within two edge lengths).
  const VertexKdTree vertices(mesh);
  std::size_t between = 0;
  for (const Vec3& p : boundary_points) {
    bool has[2] = {false, false};
    for (const Neighbour& n : vertices.within_radius(p, 2 * scene.mean_edge_length)) {
      has[scene.labels[n.vertex.idx()]] = true;
    }
    between += has[0] && has[1];
  }
  EXPECT_GT(double(between), 0.98 * double(boundary_points.size()));
  for (const Curve& c : scene.boundary) EXPECT_EQ(c.closed, spec.shape != ReliefShape::Band);
  EXPECT_EQ(scene.boundary.size() == 2 && !scene.boundary[0].closed,
            spec.shape == ReliefShape::Band);

  // The user's input: spots inside their class, contours on the background around the relief.
  const SpotVertices spots = resolve_spots(mesh, scene.spots);
  for (Vertex v : spots.relief) ASSERT_EQ(scene.labels[v.idx()], 1);
  for (Vertex v : spots.background) ASSERT_EQ(scene.labels[v.idx()], 0);
  EXPECT_GE(scene.spots.relief.size(), 3u);
  EXPECT_GE(scene.spots.background.size(), 4u);
  check_curves(ClosestPointQuery(mesh), scene.contours);
  // One contour inside each hole of the relief (one fewer than its closed boundary curves per
  // part): the bird's gap between legs and branch, the counter of the 'R'.
  const bool holed = spec.shape == ReliefShape::Bird || spec.shape == ReliefShape::Letters;
  EXPECT_EQ(scene.hole_contours, holed ? 1u : 0u);
  for (std::size_t k = 0; k < scene.contours.size(); ++k) {
    const Curve& c = scene.contours[k];
    const bool in_hole = k + scene.hole_contours >= scene.contours.size();
    EXPECT_EQ(c.closed, spec.shape != ReliefShape::Band);
    for (const Vec3& p : c.points) {
      EXPECT_EQ(scene.labels[vertices.nearest(p).vertex.idx()], 0);
      // Around the relief 3 h off it, in a hole h / 2 off its wall (the iso-line's sampling
      // and the base's curvature take a little of either).
      EXPECT_GT(boundary_tree.nearest(p).distance, (in_hole ? 0.4 : 2) * scene.relief_height);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, Scenes, ::testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const SceneSpec& s : scene_catalogue()) names.push_back(s.name);
                           return names;
                         }()),
                         test::scene_test_name);

TEST(Scene, TheBaseTruthIsTheTexturesMeanLevelAndTheHeightsAboveIt) {
  // bird-dimples lies on the plane z = 0 with dimples (depressions) of a 4 mm grid: the base
  // without texture is the plane at their mean level, the same everywhere, and the relief's
  // top stands h above the base plane, h + |mean| above the truth's base.
  const SceneSpec& spec = find_scene("bird-dimples");
  const SceneOptions options{.vertices = 8000, .noise = 0};
  const ReliefScene scene = make_scene(spec, options);
  const SceneBaseTruth truth = scene_base_truth(spec, options, scene);
  ASSERT_EQ(truth.base.size(), scene.mesh.n_vertices());
  const double mean = truth.base[0].z();
  EXPECT_LT(mean, -0.01);
  EXPECT_GT(mean, -spec.texture_depth);
  double background = 0;
  std::size_t count = 0;
  for (Vertex v : scene.mesh.vertices()) {
    ASSERT_NEAR(truth.base[v.idx()].z(), mean, 0.01 * spec.texture_depth);
    ASSERT_EQ(truth.normal[v.idx()], Vec3(0, 0, 1));
    ASSERT_NEAR(truth.height[v.idx()], scene.mesh.position(v).z() - truth.base[v.idx()].z(), 1e-12);
    if (scene.labels[v.idx()] == 0) background += truth.height[v.idx()], ++count;
  }
  EXPECT_NEAR(background / double(count), 0, 0.05 * spec.texture_depth);  // the mean level
  EXPECT_NEAR(*std::max_element(truth.height.begin(), truth.height.end()), spec.step_height - mean,
              0.01 * spec.texture_depth);
  EXPECT_THROW(scene_base_truth(spec, {.vertices = 9000}, scene), std::logic_error);
}

TEST(Scene, WeakStepIsNoHigherThanThePits) {
  const SceneSpec& lady = find_scene("lady-weak-step");
  EXPECT_LE(lady.step_height, lady.texture_depth);
  EXPECT_EQ(lady.texture, TextureKind::Pits);
}

TEST(Scene, SeedsMakeScenesReproducible) {
  const SceneSpec& spec = find_scene("figure-pits");
  const ReliefScene a = make_scene(spec, {.vertices = 5000, .seed = 9});
  const ReliefScene b = make_scene(spec, {.vertices = 5000, .seed = 9});
  const ReliefScene c = make_scene(spec, {.vertices = 5000, .seed = 10});
  EXPECT_EQ(a.mesh.positions().raw(), b.mesh.positions().raw());
  EXPECT_NE(a.mesh.positions().raw(), c.mesh.positions().raw());
  EXPECT_NEAR(double(a.mesh.n_vertices()), 5000, 100);
}

TEST(Scene, UnknownNamesAndBadSizesAreRefused) {
  try {
    find_scene("dragon");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("unknown scene 'dragon' (known: bird-dimples,"),
              std::string::npos);
  }
  EXPECT_THROW(make_scene(find_scene("bird-dimples"), {.vertices = 10}), InvalidInput);
  SceneSpec vertical = find_scene("bird-dimples");
  vertical.wall_slope_deg = 90;
  EXPECT_THROW(make_scene(vertical), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
