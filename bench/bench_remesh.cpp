// Feature-sensitive remeshing (issue 8): a 200k-triangle input to 10k triangles under 5 s,
// each finer level under 1 s per 40k triangles it makes. The side-by-side comparison with
// CGAL is bench/remesh_vs_cgal.cpp.
#include <benchmark/benchmark.h>

#include "reliefseg/parts/fs_hierarchy.h"
#include "reliefseg/synth/relief_scene.h"

namespace {

using namespace reliefseg;

const SurfaceMesh& bird200k() {
  static const SurfaceMesh mesh = make_scene(find_scene("bird-dimples"), {.vertices = 100000}).mesh;
  return mesh;
}

void BM_FsRemesh200kTo10k(benchmark::State& state) {
  const SurfaceMesh& mesh = bird200k();
  FsRemeshing r;
  for (auto _ : state) {
    r = fs_remesh(mesh, {.target_faces = 10000});
    benchmark::DoNotOptimize(r.mesh.points.raw().data());
  }
  state.counters["input_faces"] = double(mesh.n_faces());
  state.counters["faces"] = double(r.mesh.mesh.n_faces());
}
BENCHMARK(BM_FsRemesh200kTo10k)->Unit(benchmark::kSecond)->Iterations(3);

void BM_FsHierarchy10kTo40kAnd160k(benchmark::State& state) {
  const SurfaceMesh& mesh = bird200k();
  const FsRemeshing coarsest = fs_remesh(mesh, {.target_faces = 10000});
  FsHierarchy h;
  for (auto _ : state) {
    h = fs_hierarchy(mesh, coarsest, {.levels = 2});
    benchmark::DoNotOptimize(h.levels.data());
  }
  // Per level: its build (subdivision and relaxation) per 40k triangles it makes; the rest of
  // the time is the face maps to and from the input.
  for (std::size_t l = 1; l < h.levels.size(); ++l) {
    const std::string n = std::to_string(l);
    state.counters["level" + n + "_faces"] = double(h.levels[l].mesh.mesh.n_faces());
    state.counters["level" + n + "_s_per_40k"] =
        h.levels[l].seconds * 40000.0 / double(h.levels[l].mesh.mesh.n_faces());
  }
}
BENCHMARK(BM_FsHierarchy10kTo40kAnd160k)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
