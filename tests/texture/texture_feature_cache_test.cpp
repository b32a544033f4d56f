#include "reliefseg/texture/texture_feature_cache.h"

#include <gtest/gtest.h>

#include "reliefseg/core/errors.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {
namespace {

std::vector<Vertex> range(Index first, Index last) {
  std::vector<Vertex> vs;
  for (Index i = first; i < last; ++i) vs.push_back(Vertex(i));
  return vs;
}

/// Equal up to rounding: a vertex's features computed among other vertices can differ in the
/// last bits (measured: at most 3e-15 on values of order 1).
::testing::AssertionResult same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "sizes differ";
  const double d = (a - b).cwiseAbs().maxCoeff();
  if (d <= 1e-12 * std::max(1.0, b.cwiseAbs().maxCoeff())) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "largest difference " << d;
}

class FeatureCache : public ::testing::Test {
 protected:
  FeatureCache() : scene(make_scene(find_scene("bird-dimples"), {.vertices = 3000})) {
    options.radius = 4.0;
  }
  ReliefScene scene;
  TextureFeatureOptions options;
};

TEST_F(FeatureCache, GivesTheValuesOfTextureFeaturesAndComputesOnlyNewVertices) {
  TextureFeatureCache cache(scene.mesh);
  const std::vector<Vertex> first = range(0, 200), more = range(100, 400);
  EXPECT_EQ(cache.features(options, first).values,
            texture_features(scene.mesh, options, first).values);
  EXPECT_EQ(cache.stats().rows_computed, 200u);
  // the 100 vertices asked before are not computed again, and the values are the same
  const FeatureMatrix again = cache.features(options, more);
  EXPECT_TRUE(same(again.values, texture_features(scene.mesh, options, more).values));
  EXPECT_EQ(cache.stats().rows_computed, 400u);
  // a subset of the features at vertices it holds: nothing computed
  TextureFeatureOptions some = options;
  some.features = parse_features("F_69,F_13");
  EXPECT_TRUE(
      same(cache.features(some, first).values, texture_features(scene.mesh, some, first).values));
  EXPECT_EQ(cache.stats().rows_computed, 400u);
}

TEST_F(FeatureCache, ComputesEachColumnAtEveryVertexOnce) {
  TextureFeatureCache cache(scene.mesh);
  TextureFeatureOptions one = options, two = options;
  one.features = parse_features("F_69");
  two.features = parse_features("F_13,F_69");
  EXPECT_TRUE(same(cache.features(one).values, texture_features(scene.mesh, one).values));
  EXPECT_EQ(cache.stats().columns_computed, 1u);
  EXPECT_TRUE(same(cache.features(two).values, texture_features(scene.mesh, two).values));
  EXPECT_EQ(cache.stats().columns_computed, 2u);
  EXPECT_TRUE(same(cache.features(two).values, texture_features(scene.mesh, two).values));
  EXPECT_EQ(cache.stats().columns_computed, 2u);
}

TEST_F(FeatureCache, ForgetsWhatItKeptWhenTheRadiusChanges) {
  TextureFeatureCache cache(scene.mesh);
  const std::vector<Vertex> vs = range(0, 50);
  cache.features(options, vs);
  TextureFeatureOptions wider = options;
  wider.radius = 6.0;
  EXPECT_TRUE(
      same(cache.features(wider, vs).values, texture_features(scene.mesh, wider, vs).values));
  EXPECT_EQ(cache.stats().rows_computed, 100u);
  TextureFeatureOptions unresolved = options;
  unresolved.radius = 0;
  EXPECT_THROW(cache.features(unresolved, vs), InvalidInput);
  EXPECT_THROW(cache.features(options, std::vector<Vertex>{Vertex(Index(scene.mesh.n_vertices()))}),
               InvalidInput);
}

}  // namespace
}  // namespace reliefseg
