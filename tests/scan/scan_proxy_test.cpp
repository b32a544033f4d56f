#include "reliefseg/scan/scan_proxy.h"

#include <gtest/gtest.h>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/relief_scene.h"
#include "reliefseg/texture/texture_features.h"

namespace reliefseg {
namespace {

// The bird scene's 4 mm dimples at 20k vertices are 5 mean edges a period, coarser than the
// 12 a proxy would have.
TEST(ScanProxy, NoneForAMeshNoFinerThanTheTextureNeeds) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  const ProxyUse use = plan_proxy(scene.mesh, resolve_spots(scene.mesh, scene.spots));
  EXPECT_EQ(use.edge, 0);
  EXPECT_NE(use.reason.find("no finer than the texture needs"), std::string::npos) << use.reason;
  EXPECT_NEAR(use.period.period, 4, 1);
  EXPECT_DOUBLE_EQ(use.input_edge, mean_edge_length(scene.mesh));
}

TEST(ScanProxy, NoneWithoutBackgroundSpotsOrWhenNotAskedFor) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  EXPECT_EQ(plan_proxy(scene.mesh, std::nullopt).reason,
            "no background spots to measure the texture period on");
  EXPECT_EQ(plan_proxy(scene.mesh, std::nullopt, {}, TexturePeriod{}).reason,
            "no texture period measured on the background beside the contours");
  const ProxyUse off =
      plan_proxy(scene.mesh, resolve_spots(scene.mesh, scene.spots), {.enabled = false});
  EXPECT_EQ(off.edge, 0);
  EXPECT_EQ(off.reason, "no proxy asked for");
}

// Without spots, the period measured beside the contours plans the proxy as the spots' would.
TEST(ScanProxy, WithoutSpotsByThePeriodBesideTheContours) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  const ProxyOptions options{.edges_per_period = 3};
  const ProxyUse use = plan_proxy(scene.mesh, std::nullopt, options, TexturePeriod{.period = 4});
  EXPECT_EQ(use.period_from, "the background beside the contours");
  EXPECT_DOUBLE_EQ(use.edge, 4.0 / 3);
  const ProxyUse spots = plan_proxy(scene.mesh, resolve_spots(scene.mesh, scene.spots), options,
                                    TexturePeriod{.period = 4});
  EXPECT_EQ(spots.period_from, "the background spots");
  EXPECT_NE(spots.period.period, 4);
}

// With 3 edges a period asked for, the 20k bird (5 a period) is finer than that: its proxy has
// edges of about a third of the measured period, and the spots cover vertices of it.
TEST(ScanProxy, RemeshesAFinerMeshToTheEdgeAPeriodAsked) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  const ProxyOptions options{.edges_per_period = 3};
  ProxyUse use = plan_proxy(scene.mesh, resolve_spots(scene.mesh, scene.spots), options);
  ASSERT_GT(use.edge, 0) << use.reason;
  EXPECT_DOUBLE_EQ(use.edge, use.period.period / 3);
  EXPECT_DOUBLE_EQ(use.radius, kDefaultRadiusEdges / kTunedEdgesPerPeriod * use.period.period);
  const std::optional<SpotVertices> spots =
      make_proxy(ClosestPointQuery(scene.mesh), scene.spots, options, use);
  ASSERT_TRUE(spots) << use.reason;
  ASSERT_TRUE(use.mesh);
  EXPECT_NEAR(mean_edge_length(*use.mesh) / use.edge, 1, 0.15);
  EXPECT_LT(use.mesh->n_vertices(), scene.mesh.n_vertices() / 2);
  const SpotVertices on_input = resolve_spots(scene.mesh, scene.spots);
  for (const auto& [proxy, input] : {std::pair{spots->relief, on_input.relief},
                                     std::pair{spots->background, on_input.background}}) {
    EXPECT_GT(proxy.size(), 0u);
    EXPECT_LT(proxy.size(), input.size());
  }
}

TEST(ScanProxy, RefusesNonsenseOptions) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 2000});
  for (const ProxyOptions& bad : {ProxyOptions{.edges_per_period = 0},
                                  ProxyOptions{.finer_than = -1}, ProxyOptions{.iterations = 0}}) {
    EXPECT_THROW(plan_proxy(scene.mesh, std::nullopt, bad), InvalidInput);
  }
}

}  // namespace
}  // namespace reliefseg
