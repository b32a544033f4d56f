// The two snake phases of the classification approach on the 60k bird scene, from its
// classification and its rough contour (issue 6: under 0.5 s per contour).
#include <benchmark/benchmark.h>

#include "reliefseg/relief/relief_boundary.h"
#include "reliefseg/relief/relief_classification.h"
#include "reliefseg/synth/relief_scene.h"

namespace {

using namespace reliefseg;

struct Input {
  ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 60000});
  ReliefClassification classification =
      classify_relief(scene.mesh, resolve_spots(scene.mesh, scene.spots));
};

const Input& input() {
  static const Input in;
  return in;
}

void BM_TraceReliefBoundary60k(benchmark::State& state) {
  ReliefBoundary b;
  input();  // the scene and its classification, outside the timing
  for (auto _ : state) {
    b = trace_relief_boundary(input().scene.mesh, input().classification.labels,
                              input().classification.radius, input().scene.contours);
    benchmark::DoNotOptimize(b.final.data());
  }
  state.counters["contours"] = double(b.final.size());
  state.counters["coarse_s"] = b.coarse_seconds;
  state.counters["optimisation_s"] = b.optimisation_seconds;
  state.counters["coarse_iterations"] = b.coarse_reports[0].iterations;
  state.counters["final_iterations"] = b.final_reports[0].iterations;
  state.counters["final_snaxels"] = double(b.final[0].size());
}
BENCHMARK(BM_TraceReliefBoundary60k)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
