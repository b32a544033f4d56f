#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

VertexHalfedgeRange SurfaceMesh::outgoing_halfedges(Vertex v) const {
  Halfedge start = halfedge(v);
  if (start.is_valid() && is_boundary(start)) start = ccw_rotated(start);
  return VertexHalfedgeRange(this, start);
}

std::vector<Vertex> SurfaceMesh::one_ring(Vertex v) const {
  std::vector<Vertex> ring;
  for (Halfedge h : outgoing_halfedges(v)) ring.push_back(to_vertex(h));
  return ring;
}

std::vector<Face> SurfaceMesh::incident_faces(Vertex v) const {
  std::vector<Face> faces;
  for (Halfedge h : outgoing_halfedges(v)) {
    if (!is_boundary(h)) faces.push_back(face(h));
  }
  return faces;
}

std::array<Vertex, 3> SurfaceMesh::face_vertices(Face f) const {
  const Halfedge h0 = halfedge(f);
  const Halfedge h1 = next(h0);
  return {from_vertex(h0), to_vertex(h0), to_vertex(h1)};
}

std::array<Face, 3> SurfaceMesh::face_neighbours(Face f) const {
  const Halfedge h0 = halfedge(f);
  const Halfedge h1 = next(h0);
  const Halfedge h2 = next(h1);
  return {face(opposite(h0)), face(opposite(h1)), face(opposite(h2))};
}

Halfedge SurfaceMesh::find_halfedge(Vertex a, Vertex b) const {
  for (Halfedge h : outgoing_halfedges(a)) {
    if (to_vertex(h) == b) return h;
  }
  return Halfedge();
}

Index SurfaceMesh::valence(Vertex v) const {
  Index n = 0;
  for ([[maybe_unused]] Halfedge h : outgoing_halfedges(v)) ++n;
  return n;
}

}  // namespace reliefseg
