// Scene generation at the paper's size (issue 3: every scene under 2 s at 60k vertices).
#include <benchmark/benchmark.h>

#include "reliefseg/synth/relief_scene.h"

namespace {

void BM_SynthScene60k(benchmark::State& state, const reliefseg::SceneSpec* spec) {
  std::size_t vertices = 0;
  for (auto _ : state) {
    const reliefseg::ReliefScene scene = reliefseg::make_scene(*spec, {.vertices = 60000});
    vertices = scene.mesh.n_vertices();
  }
  state.counters["vertices"] = double(vertices);
}

const bool registered = [] {
  for (const reliefseg::SceneSpec& spec : reliefseg::scene_catalogue()) {
    benchmark::RegisterBenchmark(("BM_SynthScene60k/" + spec.name).c_str(), BM_SynthScene60k, &spec)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
