#include "reliefseg/relief/marked_regions.h"

#include <fmt/format.h>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/topology.h"

namespace reliefseg {

std::vector<int> keep_marked_regions(const SurfaceMesh& mesh, std::span<const int> labels,
                                     std::span<const Vertex> relief_spots) {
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
  const Regions regions = label_regions(mesh, labels);
  std::vector<char> marked(regions.count, 0);
  for (Vertex v : relief_spots) {
    if (labels[v.idx()] == 1) marked[regions.vertex_region[v]] = 1;
  }
  std::vector<int> kept(labels.begin(), labels.end());
  for (Vertex v : mesh.vertices()) {
    if (kept[v.idx()] == 1 && !marked[regions.vertex_region[v]]) kept[v.idx()] = 0;
  }
  return kept;
}

}  // namespace reliefseg
