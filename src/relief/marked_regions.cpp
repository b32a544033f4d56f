#include "reliefseg/relief/marked_regions.h"

#include <fmt/format.h>

#include <cmath>

#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/topology.h"

namespace reliefseg {

std::vector<int> keep_marked_regions(const SurfaceMesh& mesh, std::span<const int> labels,
                                     std::span<const Vertex> relief_spots, double max_gap) {
  if (labels.size() != mesh.n_vertices()) {
    throw InvalidInput(
        fmt::format("{} labels for a mesh of {} vertices", labels.size(), mesh.n_vertices()));
  }
  for (int label : labels) {
    if (label != 0 && label != 1) throw InvalidInput(fmt::format("label {} is not 0 or 1", label));
  }
  for (Vertex v : relief_spots) {
    if (v.idx() >= mesh.n_vertices()) {
      throw InvalidInput(fmt::format("spot vertex {} is not on the mesh", v.idx()));
    }
  }
  if (!std::isfinite(max_gap) || max_gap < 0) {
    throw InvalidInput(
        fmt::format("the gap bridged between relief regions ({}) must be finite "
                    "and non-negative",
                    max_gap));
  }
  const Regions regions = label_regions(mesh, labels);
  std::vector<char> marked(regions.count, 0);
  std::vector<Index> queue;  // the kept regions, in the order they are found
  auto keep = [&](Vertex v) {
    const Index region = regions.vertex_region[v];
    if (labels[v.idx()] == 1 && !marked[region]) marked[region] = 1, queue.push_back(region);
  };
  for (Vertex v : relief_spots) keep(v);
  if (max_gap > 0) {
    // Each kept region once: a bounded search from its vertices keeps the regions it reaches.
    std::vector<std::vector<Vertex>> members(regions.count);
    for (Vertex v : mesh.vertices()) {
      if (labels[v.idx()] == 1) members[regions.vertex_region[v]].push_back(v);
    }
    BoundedDijkstra dijkstra(mesh);
    for (std::size_t next = 0; next < queue.size(); ++next) {
      for (const Reached& r : dijkstra.run(members[queue[next]], max_gap)) keep(r.vertex);
    }
  }
  std::vector<int> kept(labels.begin(), labels.end());
  for (Vertex v : mesh.vertices()) {
    if (kept[v.idx()] == 1 && !marked[regions.vertex_region[v]]) kept[v.idx()] = 0;
  }
  return kept;
}

}  // namespace reliefseg
