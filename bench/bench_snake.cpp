// The two snake phases of the classification approach on the 60k bird scene, from its
// classification and its rough contour (issue 6: under 0.5 s per contour), and the smoothing
// approach's stages on the same scene (issue 7: the whole `extract --method smooth` under
// 1.5 s, timed by scripts/bench-cli).
#include <benchmark/benchmark.h>

#include "reliefseg/relief/classified_boundary.h"
#include "reliefseg/relief/relief_classification.h"
#include "reliefseg/relief/smoothed_boundary.h"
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
    b = trace_classified_boundary(SurfaceContext(input().scene.mesh), input().classification.labels,
                                  input().scene.contours,
                                  {.texture_radius = input().classification.radius})
            .boundary;
    benchmark::DoNotOptimize(b.final.data());
  }
  state.counters["contours"] = double(b.final.size());
  state.counters["coarse_s"] = b.coarse_seconds;
  state.counters["optimisation_s"] = b.optimisation_seconds;
  state.counters["coarse_iterations"] = b.coarse_reports[0].iterations;
  state.counters["final_iterations"] = b.optimisation_reports[0].iterations;
  state.counters["final_snaxels"] = double(b.final[0].curve.size());
}
BENCHMARK(BM_TraceReliefBoundary60k)->Unit(benchmark::kSecond)->Iterations(3);

void BM_SmoothMesh60k(benchmark::State& state) {
  const SurfaceMesh& mesh = input().scene.mesh;
  for (auto _ : state) {
    SurfaceMesh smoothed = smooth_mesh(mesh, {.iterations = 8});
    benchmark::DoNotOptimize(smoothed.positions().raw().data());
  }
  state.counters["vertices"] = double(mesh.n_vertices());
}
BENCHMARK(BM_SmoothMesh60k)->Unit(benchmark::kMillisecond);

void BM_TraceSmoothedBoundary60k(benchmark::State& state) {
  SmoothedBoundary s;
  for (auto _ : state) {
    s = trace_smoothed_boundary(SurfaceContext(input().scene.mesh), input().scene.contours, {});
    benchmark::DoNotOptimize(s.boundary.final.data());
  }
  state.counters["smoothing_s"] = s.smoothing_seconds;
  state.counters["smoothed_snake_s"] = s.boundary.coarse_seconds - s.smoothing_seconds;
  state.counters["optimisation_s"] = s.boundary.optimisation_seconds;
  state.counters["final_snaxels"] = double(s.boundary.final[0].curve.size());
}
BENCHMARK(BM_TraceSmoothedBoundary60k)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
