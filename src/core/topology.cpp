#include "reliefseg/core/topology.h"

#include <fmt/format.h>

#include <numeric>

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

namespace {

/// Numbers the regions of elements 0 .. n-1 that `pairs(join)` joins (join(a, b) for each pair
/// of neighbours to be in one region) in the order of their first element: a union-find whose
/// roots are their set's lowest element, so every parent is lower than its child and one pass
/// in element order turns the parents into region ids. The callers sweep the edges in order, in
/// memory order, where a flood fill over the halfedges jumped about the mesh (on a 10M-vertex
/// scan that fill was a fifth of `info`'s time).
template <class Element, class Pairs>
Index fill_regions(ElementData<Element, Index>& region, Pairs pairs) {
  std::vector<Index>& parent = region.raw();
  std::iota(parent.begin(), parent.end(), Index(0));
  const auto find = [&](Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  pairs([&](Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a < b) parent[b] = a;
    if (b < a) parent[a] = b;
  });
  Index count = 0;
  for (Index x = 0; x < Index(parent.size()); ++x) {
    parent[x] = parent[x] == x ? count++ : parent[parent[x]];
  }
  return count;
}

void check_label_count(std::size_t labels, std::size_t elements, const char* what) {
  if (labels != elements) {
    throw InvalidInput(fmt::format("{} labels for a mesh of {} {}", labels, elements, what));
  }
}

}  // namespace

Regions label_regions(const SurfaceMesh& mesh, std::span<const int> labels) {
  check_label_count(labels.size(), mesh.n_vertices(), "vertices");
  Regions result{.vertex_region = VertexData<Index>(mesh, kInvalidIndex)};
  result.count = fill_regions(result.vertex_region, [&](auto join) {
    for (Edge e : mesh.edges()) {
      const Index a = mesh.to_vertex(mesh.halfedge(e, 0)).idx();
      const Index b = mesh.to_vertex(mesh.halfedge(e, 1)).idx();
      if (labels[a] == labels[b]) join(a, b);
    }
  });
  return result;
}

FaceRegions label_face_regions(const SurfaceMesh& mesh, std::span<const int> labels) {
  check_label_count(labels.size(), mesh.n_faces(), "faces");
  FaceRegions result{.face_region = FaceData<Index>(mesh, kInvalidIndex)};
  result.count = fill_regions(result.face_region, [&](auto join) {
    for (Edge e : mesh.edges()) {
      const Face f = mesh.face(mesh.halfedge(e, 0)), g = mesh.face(mesh.halfedge(e, 1));
      if (f.is_valid() && g.is_valid() && labels[f.idx()] == labels[g.idx()])
        join(f.idx(), g.idx());
    }
  });
  return result;
}

Components connected_components(const SurfaceMesh& mesh) {
  Components result{.vertex_component = VertexData<Index>(mesh, kInvalidIndex),
                    .face_component = FaceData<Index>(mesh, kInvalidIndex)};
  result.count = fill_regions(result.vertex_component, [&](auto join) {
    for (Edge e : mesh.edges()) {
      join(mesh.to_vertex(mesh.halfedge(e, 0)).idx(), mesh.to_vertex(mesh.halfedge(e, 1)).idx());
    }
  });
  for (Face f : mesh.faces()) {
    result.face_component[f] = result.vertex_component[mesh.to_vertex(mesh.halfedge(f))];
  }
  return result;
}

}  // namespace reliefseg
