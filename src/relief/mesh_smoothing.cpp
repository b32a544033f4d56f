#include "reliefseg/relief/mesh_smoothing.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

/// The neighbours each vertex is averaged over, in compressed rows.
struct UmbrellaGraph {
  std::vector<Index> offsets{0};
  std::vector<Vertex> neighbours;

  explicit UmbrellaGraph(const SurfaceMesh& mesh) {
    offsets.reserve(mesh.n_vertices() + 1);
    for (Vertex v : mesh.vertices()) {
      if (!mesh.is_isolated(v) && mesh.is_boundary(v)) {
        // The halfedge of a boundary vertex is its outgoing boundary halfedge.
        const Halfedge out = mesh.halfedge(v);
        neighbours.push_back(mesh.to_vertex(out));
        neighbours.push_back(mesh.from_vertex(mesh.prev(out)));
      } else if (!mesh.is_isolated(v)) {
        for (Halfedge h : mesh.outgoing_halfedges(v)) neighbours.push_back(mesh.to_vertex(h));
      }
      offsets.push_back(Index(neighbours.size()));
    }
  }
};

void umbrella_step(const UmbrellaGraph& graph, double lambda, const VertexData<Vec3>& from,
                   VertexData<Vec3>& to) {
  const auto n = std::int64_t(graph.offsets.size() - 1);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vertex v{Index(i)};
    const Index begin = graph.offsets[std::size_t(i)], end = graph.offsets[std::size_t(i) + 1];
    if (begin == end) {
      to[v] = from[v];
      continue;
    }
    Vec3 mean = Vec3::Zero();
    for (Index k = begin; k < end; ++k) mean += from[graph.neighbours[std::size_t(k)]];
    mean /= double(end - begin);
    to[v] = from[v] + lambda * (mean - from[v]);
  }
}

}  // namespace

SurfaceMesh smooth_mesh(const SurfaceMesh& mesh, const SmoothingOptions& options) {
  if (options.iterations < 0) {
    throw InvalidInput(
        fmt::format("{} smoothing iterations: must not be negative", options.iterations));
  }
  SurfaceMesh smoothed = mesh;
  const UmbrellaGraph graph(mesh);
  VertexData<Vec3> scratch = mesh.positions();
  const auto step = [&](double lambda) {
    umbrella_step(graph, lambda, smoothed.positions(), scratch);
    std::swap(smoothed.positions(), scratch);
  };
  for (int i = 0; i < options.iterations; ++i) {
    if (options.scheme == SmoothingScheme::Laplacian) {
      step(1.0);
    } else {
      step(0.5);
      step(-0.53);
    }
  }
  return smoothed;
}

int default_smoothing_iterations(double texture_radius, double mean_edge) {
  if (!(texture_radius > 0) || !(mean_edge > 0)) {
    throw InvalidInput(fmt::format("texture radius {} and mean edge length {} must be positive",
                                   texture_radius, mean_edge));
  }
  const double ratio = texture_radius / mean_edge;
  return std::clamp(int(std::lround(ratio * ratio / 12.5)), 5, 40);
}

}  // namespace reliefseg
