#include "reliefseg/scan/proxy_extraction.h"

#include <gtest/gtest.h>

#include "reliefseg/synth/relief_scene.h"
#include "test_support.h"

namespace reliefseg {
namespace {

// The bird scene's 4 mm dimples at 20k vertices are 5 mean edges a period, coarser than the
// 12 a proxy would have: the extraction runs on the input.
TEST(ProxyExtraction, RunsOnTheInputWhenItIsNoFinerThanTheTextureNeeds) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  const ScanExtraction x = extract_relief_from_scan(scene.mesh, scene.spots, scene.contours);
  EXPECT_FALSE(x.proxy.mesh);
  EXPECT_NE(x.proxy.reason.find("no finer than the texture needs"), std::string::npos)
      << x.proxy.reason;
  EXPECT_NEAR(x.proxy.period.period, 4, 1);
  ASSERT_FALSE(x.relief.failure) << x.relief.failure->message;
  EXPECT_GT(test::scene_kappa(scene, x.relief.labels), 0.95);
}

// Without spots the period is measured beside the contour: the 20k bird is no finer than it
// needs, and the extraction runs on the input.
TEST(ProxyExtraction, WithoutBackgroundSpotsMeasuresThePeriodBesideTheContours) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  const ScanExtraction x = extract_relief_from_scan(scene.mesh, std::nullopt, scene.contours,
                                                    {.method = ExtractionMethod::Smooth});
  EXPECT_FALSE(x.proxy.mesh);
  EXPECT_EQ(x.proxy.period_from, "the background beside the contours");
  EXPECT_NEAR(x.proxy.period.period, 4, 0.6);
  EXPECT_NE(x.proxy.reason.find("no finer than the texture needs"), std::string::npos)
      << x.proxy.reason;
}

}  // namespace
}  // namespace reliefseg
