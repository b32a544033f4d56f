// Fixed draws of the random scene family (synth/random_scene.h) by each method at 14k vertices,
// with floors 0.02 under what `make accuracy` measured on them (training seeds 1-20; the
// figures reported in docs/accuracy.md are of seeds 10001-10040). A draw the pipeline fails on
// must say so: no result, not a wrong one.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/synth/random_scene.h"
#include "reliefseg/synth/relief_scene.h"
#include "test_support.h"

namespace reliefseg {
namespace {

struct Expected {
  std::uint64_t seed;
  ExtractionMethod method;
  std::optional<double> kappa;  ///< the floor; none: the run must fail
};

class RandomScenes : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(RandomScenes, EachMethodReachesItsFloorOrFails) {
  static const std::vector<Expected> expected = {{1, ExtractionMethod::Classify, std::nullopt},
                                                 {1, ExtractionMethod::Smooth, 0.893},
                                                 {1, ExtractionMethod::Auto, 0.893},
                                                 {2, ExtractionMethod::Classify, 0.968},
                                                 {2, ExtractionMethod::Smooth, std::nullopt},
                                                 {2, ExtractionMethod::Auto, 0.968},
                                                 {4, ExtractionMethod::Classify, 0.923},
                                                 {4, ExtractionMethod::Smooth, 0.923},
                                                 {4, ExtractionMethod::Auto, 0.923},
                                                 {13, ExtractionMethod::Smooth, 0.953},
                                                 {13, ExtractionMethod::Auto, 0.953},
                                                 {13, ExtractionMethod::Classify, std::nullopt}};
  const RandomScene random = make_random_scene({.seed = GetParam(), .vertices = 14000});
  const ReliefScene& scene = random.scene;
  const SpotVertices spots = resolve_spots(scene.mesh, scene.spots);
  for (const Expected& e : expected) {
    if (e.seed != GetParam()) continue;
    const ReliefExtraction x =
        extract_relief(scene.mesh, spots, scene.contours, {.method = e.method});
    if (!e.kappa) {
      EXPECT_TRUE(x.failure) << "method " << int(e.method);
      continue;
    }
    ASSERT_FALSE(x.failure) << x.failure->message;
    const double kappa = test::scene_kappa(scene, x.labels);
    std::printf("random-%llu method %d: kappa %.3f\n", static_cast<unsigned long long>(e.seed),
                int(e.method), kappa);
    EXPECT_GE(kappa, *e.kappa);
  }
}

TEST(ReliefExtraction, ClassifiedReliefAtTheMeshBorderIsNotLeftOut) {
  // band-grooves at 60k vertices: the classifier takes background within r of the plaque's
  // left and right borders for relief (balls cut by the border); 960 of the 981 vertices that
  // made the left-out check refuse the result lay there.
  const ReliefScene scene = make_scene(find_scene("band-grooves"), {.vertices = 60000});
  const ReliefExtraction x = extract_relief(scene.mesh, resolve_spots(scene.mesh, scene.spots),
                                            scene.contours, {.method = ExtractionMethod::Classify});
  ASSERT_FALSE(x.failure) << x.failure->message;
  const double kappa = test::scene_kappa(scene, x.labels);
  EXPECT_GE(kappa, 0.97);
}

TEST(ReliefExtraction, BandsWithoutSpotsGiveNoConfidentWrongAnswer) {
  // Training draws of bands at 14k vertices where smoothing left the open contours on
  // contradicting sides (one with the relief towards the other, one away; on seed 127 one
  // shrank to a stub at the border): exit 0 at kappa 0.23, 0.61 and 0.46 before the region's
  // boundary away from the contours was checked.
  for (const std::uint64_t seed : {127, 155, 330}) {
    const ReliefScene scene = make_random_scene({.seed = seed, .vertices = 14000}).scene;
    const ReliefExtraction x = extract_relief(scene.mesh, std::nullopt, scene.contours,
                                              {.method = ExtractionMethod::Smooth});
    if (x.failure) {
      std::printf("random-%llu: %s\n", static_cast<unsigned long long>(seed),
                  x.failure->message.c_str());
      continue;
    }
    EXPECT_GE(test::scene_kappa(scene, x.labels), 0.85) << "random-" << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomScenes, ::testing::Values(1, 2, 4, 13),
                         [](const auto& info) { return "random_" + std::to_string(info.param); });

}  // namespace
}  // namespace reliefseg
