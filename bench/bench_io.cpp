// Loading a 1M-vertex binary PLY (issue 2: under 0.5 s on the 2-core machine), and building
// a mesh round one vertex of degree 1M (issue 32: linear in the degree).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "reliefseg/core/io.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/synth/primitives.h"

namespace {

namespace fs = std::filesystem;

/// A 1000 x 1000-cell grid (1,002,001 vertices, 2M faces) written once as binary PLY.
const fs::path& million_vertex_ply() {
  static const fs::path path = [] {
    const fs::path p =
        fs::temp_directory_path() / ("reliefseg-bench-" + std::to_string(::getpid()) + ".ply");
    reliefseg::write_mesh(p, reliefseg::make_plane({.nx = 1000, .ny = 1000, .jitter = 0.2}));
    return p;
  }();
  return path;
}

void BM_ReadBinaryPly1M(benchmark::State& state) {
  const fs::path& path = million_vertex_ply();
  std::size_t vertices = 0;
  for (auto _ : state) {
    const reliefseg::BuiltMesh built = reliefseg::read_mesh(path);
    vertices = built.mesh.n_vertices();
    benchmark::DoNotOptimize(built.mesh.n_halfedges());
  }
  state.counters["vertices"] = double(vertices);
  state.counters["MB"] = double(fs::file_size(path)) / 1e6;
}
BENCHMARK(BM_ReadBinaryPly1M)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_WriteBinaryPly1M(benchmark::State& state) {
  const reliefseg::BuiltMesh built = reliefseg::read_mesh(million_vertex_ply());
  const fs::path out = million_vertex_ply().string() + ".out.ply";
  for (auto _ : state) reliefseg::write_mesh(out, built.mesh);
  fs::remove(out);
}
BENCHMARK(BM_WriteBinaryPly1M)->Unit(benchmark::kMillisecond);

void BM_BuildFan1M(benchmark::State& state) {
  const reliefseg::Index n = 1 << 20;
  reliefseg::PolygonSoup fan;
  fan.points.emplace_back(0, 0, 0);
  for (reliefseg::Index i = 0; i < n; ++i) {
    const double a = 2 * M_PI * double(i) / double(n);
    fan.points.emplace_back(std::cos(a), std::sin(a), 0);
  }
  for (reliefseg::Index i = 0; i < n; ++i) {
    fan.add_face(std::vector<reliefseg::Index>{0, 1 + i, 1 + (i + 1) % n});
  }
  for (auto _ : state) {
    const reliefseg::BuiltMesh built = reliefseg::build_mesh(fan);
    benchmark::DoNotOptimize(built.mesh.n_halfedges());
  }
  state.counters["degree"] = double(n);
}
BENCHMARK(BM_BuildFan1M)->Unit(benchmark::kMillisecond);

struct Cleanup {
  ~Cleanup() {
    std::error_code ec;
    fs::remove(million_vertex_ply(), ec);
  }
} cleanup;

}  // namespace
