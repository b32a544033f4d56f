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
