// Part segmentation (issue 9): a 10k-triangle FS mesh into 6 parts under 1 s (the paper: 142 s
// for pairwise distances and clustering), the whole partition of a 50k-face model under 3 s.
// The 1M-face run with its peak memory is in scripts/bench-cli; the Princeton benchmark's
// scores in bench/psb_benchmark.cpp.
#include <benchmark/benchmark.h>

#include <numeric>

#include "reliefseg/core/io.h"
#include "reliefseg/parts/partition.h"

namespace {

using namespace reliefseg;

/// Princeton benchmark model 281, the armadillo: 50,542 faces.
const SurfaceMesh& armadillo() {
  static const SurfaceMesh mesh =
      read_mesh(std::string(RELIEFSEG_DATA_DIR) + "/psb-dev/off/281.off").mesh;
  return mesh;
}

void BM_SegmentFsMesh10kInto6(benchmark::State& state) {
  const FsRemeshing fs = fs_remesh(armadillo(), {.target_faces = 10000});
  std::vector<Index> all(fs.mesh.mesh.n_faces());
  std::iota(all.begin(), all.end(), Index(0));
  KMeansResult r;
  for (auto _ : state) {
    const TriangleDistances d = triangle_distances(fs.mesh);
    r = kmeans_segmentation(d.graph, all, {.k = 6});
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["fs_faces"] = double(all.size());
  state.counters["iterations"] = r.iterations;
}
BENCHMARK(BM_SegmentFsMesh10kInto6)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_Partition50kInto6(benchmark::State& state) {
  PartitionOptions options;
  options.k = 6;
  PartitionResult r;
  for (auto _ : state) {
    r = partition(armadillo(), options);
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["input_faces"] = double(armadillo().n_faces());
  state.counters["remeshing_s"] = r.seconds.remeshing;
  state.counters["distances_s"] = r.seconds.distances;
  state.counters["clustering_s"] = r.seconds.clustering;
  state.counters["smoothing_s"] = r.seconds.smoothing;
}
BENCHMARK(BM_Partition50kInto6)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
