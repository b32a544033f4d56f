#include "reliefseg/core/topology.h"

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

Components connected_components(const SurfaceMesh& mesh) {
  Components result{.vertex_component = VertexData<Index>(mesh, kInvalidIndex),
                    .face_component = FaceData<Index>(mesh, kInvalidIndex)};
  std::vector<Vertex> stack;
  for (Vertex seed : mesh.vertices()) {
    if (result.vertex_component[seed] != kInvalidIndex) continue;
    const Index id = result.count++;
    result.vertex_component[seed] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Vertex v = stack.back();
      stack.pop_back();
      for (Halfedge h : mesh.outgoing_halfedges(v)) {
        const Vertex w = mesh.to_vertex(h);
        if (result.vertex_component[w] != kInvalidIndex) continue;
        result.vertex_component[w] = id;
        stack.push_back(w);
      }
    }
  }
  for (Face f : mesh.faces()) {
    result.face_component[f] = result.vertex_component[mesh.to_vertex(mesh.halfedge(f))];
  }
  return result;
}

}  // namespace reliefseg
