// Heat-method geodesics on a 100k-vertex mesh (issue 2: factorisation under 1 s, each further
// source under 30 ms) and Dijkstra balls of the texture radius.
#include <benchmark/benchmark.h>

#include <array>

#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/heat_geodesics.h"
#include "reliefseg/synth/primitives.h"

namespace {

using namespace reliefseg;

/// 317 x 317 = 100,489 vertices, an open jittered patch like a scan.
const SurfaceMesh& patch_100k() {
  static const SurfaceMesh mesh = make_plane({.nx = 316, .ny = 316, .jitter = 0.25});
  return mesh;
}

void BM_HeatFactorise100k(benchmark::State& state) {
  const SurfaceMesh& mesh = patch_100k();
  for (auto _ : state) {
    HeatGeodesicSolver solver(mesh);
    benchmark::DoNotOptimize(&solver);
  }
  state.counters["vertices"] = double(mesh.n_vertices());
}
BENCHMARK(BM_HeatFactorise100k)->Unit(benchmark::kMillisecond);

void BM_HeatDistance100k(benchmark::State& state) {
  const SurfaceMesh& mesh = patch_100k();
  const HeatGeodesicSolver solver(mesh);
  Index source = 0;
  for (auto _ : state) {
    const VertexData<double> d = solver.distances(std::array{Vertex(source)});
    benchmark::DoNotOptimize(d.raw().data());
    source = (source + 7919) % Index(mesh.n_vertices());
  }
}
BENCHMARK(BM_HeatDistance100k)->Unit(benchmark::kMillisecond);

/// One geodesic ball of radius 8 x mean edge length (the texture radius default) per vertex.
void BM_DijkstraBall8h(benchmark::State& state) {
  const SurfaceMesh& mesh = patch_100k();
  const double radius = 8 * mean_edge_length(mesh);
  BoundedDijkstra dijkstra(mesh);
  Index source = 0;
  std::size_t reached = 0;
  for (auto _ : state) {
    reached = dijkstra.run(std::array{Vertex(source)}, radius).size();
    source = (source + 7919) % Index(mesh.n_vertices());
  }
  state.counters["ball_vertices"] = double(reached);
}
BENCHMARK(BM_DijkstraBall8h)->Unit(benchmark::kMicrosecond);

}  // namespace
