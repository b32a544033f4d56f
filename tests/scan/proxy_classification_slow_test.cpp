#include <gtest/gtest.h>

#include "reliefseg/scan/proxy_classification.h"
#include "reliefseg/synth/relief_scene.h"
#include "test_support.h"

namespace reliefseg {
namespace {

// The same scene at 60k vertices and at 300k (20 edges a period, where r = 8 edges is 0.4
// periods): the finer scan is classified on a proxy of 12 edges a period, and its per-vertex
// labels are at least as accurate as the 60k scan's own (r = 8 edges is 0.85 periods there,
// 0.67 on the proxy, and the halo of relief lost at the relief's border is narrower).
TEST(ProxyClassification, AFinerScanOfTheSceneIsClassifiedAsAccurately) {
  const SceneSpec& spec = find_scene("bird-dimples");
  const ReliefScene coarse = make_scene(spec, {.vertices = 60000});
  const ScanClassification at_60k = classify_scan(coarse.mesh, coarse.spots);
  EXPECT_FALSE(at_60k.proxy.mesh);
  const double kappa = test::scene_kappa(coarse, at_60k.classification.labels);
  EXPECT_GT(kappa, 0.85);
  const ReliefScene fine = make_scene(spec, {.vertices = 300000});
  const ScanClassification x = classify_scan(fine.mesh, fine.spots);
  ASSERT_TRUE(x.proxy.mesh) << x.proxy.reason;
  EXPECT_LT(x.proxy.mesh->n_vertices(), fine.mesh.n_vertices() / 2);
  EXPECT_GT(test::scene_kappa(fine, x.classification.labels), kappa - 0.01);
}

}  // namespace
}  // namespace reliefseg
