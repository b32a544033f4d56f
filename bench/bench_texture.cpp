// Texture features on a 60k-vertex scene with r = 8 mean edge lengths (issue 4: all 81 under
// 2 s, the planarity mean over the 3 balls under 0.2 s).
#include <benchmark/benchmark.h>

#include "reliefseg/synth/relief_scene.h"
#include "reliefseg/texture/texture_features.h"

namespace {

using namespace reliefseg;

const ReliefScene& scene_60k() {
  static const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 60000});
  return scene;
}

void BM_LocalProperties60k(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(local_properties(scene_60k().mesh).planarity.raw().data());
}
BENCHMARK(BM_LocalProperties60k)->Unit(benchmark::kMillisecond);

void BM_Features60k(benchmark::State& state, const char* features) {
  for (auto _ : state) {
    const FeatureMatrix f =
        texture_features(scene_60k().mesh, {.features = parse_features(features)});
    benchmark::DoNotOptimize(f.values.data());
  }
}
BENCHMARK_CAPTURE(BM_Features60k, all81, "all")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Features60k, planarity_mean_3_balls, "F_21,F_22,F_23")
    ->Unit(benchmark::kMillisecond);

}  // namespace
