#include "reliefseg/relief/marked_regions.h"

#include <fmt/format.h>

#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

/// Relabels background every relief region that no seed reaches.
void drop_unmarked(const SurfaceMesh& mesh, std::vector<int>& labels,
                   std::span<const Vertex> seeds) {
  constexpr int label = 1;
  std::vector<char> reached(labels.size(), 0);
  std::vector<Vertex> stack;
  for (Vertex seed : seeds) {
    if (labels[seed.idx()] != label || reached[seed.idx()]) continue;
    reached[seed.idx()] = 1;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Vertex v = stack.back();
      stack.pop_back();
      for (Halfedge h : mesh.outgoing_halfedges(v)) {
        const Vertex w = mesh.to_vertex(h);
        if (labels[w.idx()] == label && !reached[w.idx()]) {
          reached[w.idx()] = 1;
          stack.push_back(w);
        }
      }
    }
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == label && !reached[i]) labels[i] = 0;
  }
}

}  // namespace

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
  std::vector<int> kept(labels.begin(), labels.end());
  drop_unmarked(mesh, kept, relief_spots);
  return kept;
}

}  // namespace reliefseg
