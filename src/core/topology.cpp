#include "reliefseg/core/topology.h"

#include <fmt/format.h>

#include "reliefseg/core/errors.h"

namespace reliefseg {

std::vector<std::vector<Halfedge>> boundary_loops(const SurfaceMesh& mesh) {
  std::vector<std::vector<Halfedge>> loops;
  HalfedgeData<char> visited(mesh, 0);
  for (Halfedge start : mesh.halfedges()) {
    if (!mesh.is_boundary(start) || visited[start]) continue;
    std::vector<Halfedge> loop;
    Halfedge h = start;
    do {
      visited[h] = 1;
      loop.push_back(h);
      h = mesh.next(h);
    } while (h != start);
    loops.push_back(std::move(loop));
  }
  return loops;
}

Regions label_regions(const SurfaceMesh& mesh, std::span<const int> labels) {
  if (labels.size() != mesh.n_vertices()) {
    throw InvalidInput(
        fmt::format("{} labels for a mesh of {} vertices", labels.size(), mesh.n_vertices()));
  }
  Regions result{.vertex_region = VertexData<Index>(mesh, kInvalidIndex)};
  std::vector<Vertex> stack;
  for (Vertex seed : mesh.vertices()) {
    if (result.vertex_region[seed] != kInvalidIndex) continue;
    const Index id = result.count++;
    result.vertex_region[seed] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Vertex v = stack.back();
      stack.pop_back();
      for (Halfedge h : mesh.outgoing_halfedges(v)) {
        const Vertex w = mesh.to_vertex(h);
        if (result.vertex_region[w] != kInvalidIndex || labels[w.idx()] != labels[v.idx()])
          continue;
        result.vertex_region[w] = id;
        stack.push_back(w);
      }
    }
  }
  return result;
}

FaceRegions label_face_regions(const SurfaceMesh& mesh, std::span<const int> labels) {
  if (labels.size() != mesh.n_faces()) {
    throw InvalidInput(
        fmt::format("{} labels for a mesh of {} faces", labels.size(), mesh.n_faces()));
  }
  FaceRegions result{.face_region = FaceData<Index>(mesh, kInvalidIndex)};
  std::vector<Face> stack;
  for (Face seed : mesh.faces()) {
    if (result.face_region[seed] != kInvalidIndex) continue;
    const Index id = result.count++;
    result.face_region[seed] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Face f = stack.back();
      stack.pop_back();
      for (Face g : mesh.face_neighbours(f)) {
        if (!g.is_valid() || result.face_region[g] != kInvalidIndex ||
            labels[g.idx()] != labels[f.idx()])
          continue;
        result.face_region[g] = id;
        stack.push_back(g);
      }
    }
  }
  return result;
}

Components connected_components(const SurfaceMesh& mesh) {
  Regions regions = label_regions(mesh, std::vector<int>(mesh.n_vertices(), 0));
  Components result{.vertex_component = std::move(regions.vertex_region),
                    .face_component = FaceData<Index>(mesh, kInvalidIndex),
                    .count = regions.count};
  for (Face f : mesh.faces()) {
    result.face_component[f] = result.vertex_component[mesh.to_vertex(mesh.halfedge(f))];
  }
  return result;
}

}  // namespace reliefseg
