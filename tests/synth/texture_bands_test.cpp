#include "reliefseg/synth/texture_bands.h"

#include <gtest/gtest.h>

#include <cmath>

#include "reliefseg/core/errors.h"
#include "test_support.h"

namespace reliefseg {
namespace {

TEST(TextureBands, ThreeEqualBandsEachDisplacedByItsOwnTexture) {
  const TextureBands bands = make_texture_bands(
      {.base = SceneBase::Plane, .texture_depth = 0.8, .texture_period = 8, .vertices = 6000});
  test::expect_valid_connectivity(bands.mesh);
  EXPECT_NEAR(double(bands.mesh.n_vertices()), 6000, 200);
  ASSERT_EQ(bands.band.size(), bands.mesh.n_vertices());
  std::size_t count[3] = {0, 0, 0};
  double low[3] = {1e9, 1e9, 1e9}, high[3] = {-1e9, -1e9, -1e9};
  for (Vertex v : bands.mesh.vertices()) {
    const Vec3& p = bands.mesh.position(v);
    const int b = bands.band[v.idx()];
    ASSERT_GE(b, 0);
    ASSERT_LE(b, 2);
    EXPECT_EQ(b, std::min(2, int(3 * p.y() / 70.0))) << "bands follow the patch's height";
    ++count[b];
    low[b] = std::min(low[b], p.z());
    high[b] = std::max(high[b], p.z());
  }
  for (int b = 0; b < 3; ++b) EXPECT_NEAR(double(count[b]) / 6000, 1.0 / 3, 0.03);
  // Bumps rise above the base, grooves and knurl sink below it, each by about the depth.
  EXPECT_NEAR(low[0], 0.0, 1e-12);
  EXPECT_NEAR(high[0], 0.8, 0.1);
  EXPECT_NEAR(high[1], 0.0, 1e-3);
  EXPECT_NEAR(low[1], -0.8, 0.05);
  EXPECT_LE(high[2], 1e-12);
  EXPECT_NEAR(low[2], -0.8, 0.1);
}

TEST(TextureBands, OnACylinderEveryVertexLiesWithinTheDepthOfItsRadius) {
  const TextureBands bands = make_texture_bands({.vertices = 3000});
  for (Vertex v : bands.mesh.vertices()) {
    const Vec3& p = bands.mesh.position(v);
    const double r = std::hypot(p.x(), p.z());
    EXPECT_GE(r, 35 - 0.8 - 1e-9);
    EXPECT_LE(r, 35 + 0.8 + 1e-9);
  }
}

TEST(TextureBands, RefusesBadOptions) {
  EXPECT_THROW(make_texture_bands({.vertices = 999}), InvalidInput);
  EXPECT_THROW(make_texture_bands({.texture_depth = -1}), InvalidInput);
  EXPECT_THROW(make_texture_bands({.texture_period = 0}), InvalidInput);
  EXPECT_THROW(make_texture_bands({.noise = -0.1}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
