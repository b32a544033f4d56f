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

namespace {

/// Gives every element its region's id, regions being elements joined through
/// `neighbours(element, visit)` with equal labels, numbered in the order of their first
/// element; returns how many there are.
template <class Element, class Elements, class Neighbours>
Index fill_regions(const Elements& elements, std::span<const int> labels,
                   ElementData<Element, Index>& region, Neighbours neighbours) {
  Index count = 0;
  std::vector<Element> stack;
  for (Element seed : elements) {
    if (region[seed] != kInvalidIndex) continue;
    const Index id = count++;
    region[seed] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Element e = stack.back();
      stack.pop_back();
      neighbours(e, [&](Element n) {
        if (!n.is_valid() || region[n] != kInvalidIndex || labels[n.idx()] != labels[e.idx()])
          return;
        region[n] = id;
        stack.push_back(n);
      });
    }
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
  result.count =
      fill_regions(mesh.vertices(), labels, result.vertex_region, [&](Vertex v, auto visit) {
        for (Halfedge h : mesh.outgoing_halfedges(v)) visit(mesh.to_vertex(h));
      });
  return result;
}

FaceRegions label_face_regions(const SurfaceMesh& mesh, std::span<const int> labels) {
  check_label_count(labels.size(), mesh.n_faces(), "faces");
  FaceRegions result{.face_region = FaceData<Index>(mesh, kInvalidIndex)};
  result.count = fill_regions(mesh.faces(), labels, result.face_region, [&](Face f, auto visit) {
    for (Face g : mesh.face_neighbours(f)) visit(g);
  });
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
