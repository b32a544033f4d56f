// Relief classification on a 60k-vertex scene with about 6k training vertices (issue 5: SFFS
// under 10 s, training under 1 s, classifying every vertex under 0.5 s, all of it under 15 s).
#include <benchmark/benchmark.h>

#include "reliefseg/relief/relief_classification.h"
#include "reliefseg/synth/relief_scene.h"

namespace {

using namespace reliefseg;

struct Input {
  ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 60000});
  SpotVertices spots;
  Input() {
    // The scene's spots grown by 8%: about 6k training vertices.
    TrainingSpots grown = scene.spots;
    for (auto* spots : {&grown.relief, &grown.background}) {
      for (Spot& spot : *spots) spot.radius *= 1.08;
    }
    spots = resolve_spots(scene.mesh, grown);
  }
};

const Input& input() {
  static const Input in;
  return in;
}

void BM_Classify60k(benchmark::State& state, FeatureStrategy strategy) {
  ReliefClassification r;
  for (auto _ : state) {
    r = classify_relief(input().scene.mesh, input().spots, {.strategy = strategy});
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["training_vertices"] = double(r.relief_samples + r.background_samples);
  state.counters["features"] = double(r.features.size());
  state.counters["features_at_spots_s"] = r.seconds.training_features;
  state.counters["selection_s"] = r.seconds.selection;
  state.counters["training_s"] = r.seconds.training;
  state.counters["mesh_features_s"] = r.seconds.mesh_features;
  state.counters["prediction_s"] = r.seconds.prediction;
}
BENCHMARK_CAPTURE(BM_Classify60k, sffs, FeatureStrategy::Sffs)
    ->Unit(benchmark::kSecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Classify60k, all, FeatureStrategy::All)
    ->Unit(benchmark::kSecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Classify60k, kappa, FeatureStrategy::Kappa)
    ->Unit(benchmark::kSecond)
    ->Iterations(3);

}  // namespace
