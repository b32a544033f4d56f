#include "reliefseg/core/editable_mesh.h"

#include <cassert>

namespace reliefseg {

EditableMesh::EditableMesh(const SurfaceMesh& mesh)
    : SurfaceMesh(mesh),
      vertex_deleted_(mesh.n_vertices(), 0),
      edge_deleted_(mesh.n_edges(), 0),
      face_deleted_(mesh.n_faces(), 0),
      live_faces_(mesh.n_faces()) {}

Vertex EditableMesh::add_vertex() {
  vertex_halfedge_.emplace_back();
  positions_.raw().emplace_back(Vec3::Zero());
  vertex_deleted_.push_back(0);
  return Vertex(Index(vertex_halfedge_.size() - 1));
}

Halfedge EditableMesh::new_edge(Vertex from, Vertex to) {
  const Halfedge h(Index(to_vertex_.size()));
  to_vertex_.push_back(to);
  to_vertex_.push_back(from);
  next_.resize(to_vertex_.size());
  prev_.resize(to_vertex_.size());
  face_.resize(to_vertex_.size());
  edge_deleted_.push_back(0);
  return h;
}

Face EditableMesh::new_face(Halfedge h) {
  face_halfedge_.push_back(h);
  face_deleted_.push_back(0);
  ++live_faces_;
  return Face(Index(face_halfedge_.size() - 1));
}

// pmp-library's SurfaceMesh::split(Edge, Vertex) for triangles.
void EditableMesh::split(Edge e, Vertex v) {
  const Halfedge h0 = halfedge(e, 0), o0 = halfedge(e, 1);
  const Vertex v2 = to_vertex(o0);
  const Halfedge e1 = new_edge(v, v2), t1 = opposite(e1);
  const Face f0 = face(h0), f3 = face(o0);
  vertex_halfedge_[v.idx()] = h0;
  to_vertex_[o0.idx()] = v;

  if (!is_boundary(h0)) {
    const Halfedge h1 = next(h0), h2 = next(h1);
    const Vertex v1 = to_vertex(h1);
    const Halfedge e0 = new_edge(v, v1), t0 = opposite(e0);
    const Face f1 = new_face(h2);
    face_halfedge_[f0.idx()] = h0;
    face_[h1.idx()] = f0;
    face_[t0.idx()] = f0;
    face_[h0.idx()] = f0;
    face_[h2.idx()] = f1;
    face_[t1.idx()] = f1;
    face_[e0.idx()] = f1;
    set_next(h0, h1);
    set_next(h1, t0);
    set_next(t0, h0);
    set_next(e0, h2);
    set_next(h2, t1);
    set_next(t1, e0);
  } else {
    set_next(prev(h0), t1);
    set_next(t1, h0);
  }

  if (!is_boundary(o0)) {
    const Halfedge o1 = next(o0), o2 = next(o1);
    const Vertex v3 = to_vertex(o1);
    const Halfedge e2 = new_edge(v, v3), t2 = opposite(e2);
    const Face f2 = new_face(o1);
    face_halfedge_[f3.idx()] = o0;
    face_[o1.idx()] = f2;
    face_[t2.idx()] = f2;
    face_[e1.idx()] = f2;
    face_[o2.idx()] = f3;
    face_[o0.idx()] = f3;
    face_[e2.idx()] = f3;
    set_next(e1, o1);
    set_next(o1, t2);
    set_next(t2, e1);
    set_next(o0, e2);
    set_next(e2, o2);
    set_next(o2, o0);
  } else {
    set_next(e1, next(o0));
    set_next(o0, e1);
    vertex_halfedge_[v.idx()] = e1;
  }
  if (halfedge(v2) == h0) vertex_halfedge_[v2.idx()] = t1;
}

bool EditableMesh::is_collapse_ok(Halfedge v0v1) const {
  const Halfedge v1v0 = opposite(v0v1);
  const Vertex v0 = to_vertex(v1v0), v1 = to_vertex(v0v1);
  Vertex vl, vr;
  if (!is_boundary(v0v1)) {
    const Halfedge h1 = next(v0v1), h2 = next(h1);
    vl = to_vertex(h1);
    if (is_boundary(opposite(h1)) && is_boundary(opposite(h2))) return false;
  }
  if (!is_boundary(v1v0)) {
    const Halfedge h1 = next(v1v0), h2 = next(h1);
    vr = to_vertex(h1);
    if (is_boundary(opposite(h1)) && is_boundary(opposite(h2))) return false;
  }
  if (vl == vr) return false;
  // An interior vertex beside the edge must keep valence 3 or more (no collapsing a
  // tetrahedron into a two-faced pillow).
  for (Vertex v : {vl, vr}) {
    if (v.is_valid() && !is_boundary(v) && valence(v) < 4) return false;
  }
  if (is_boundary(v0) && is_boundary(v1) && !is_boundary(v0v1) && !is_boundary(v1v0)) {
    return false;
  }
  for (Halfedge h : outgoing_halfedges(v0)) {
    const Vertex vv = to_vertex(h);
    if (vv != v1 && vv != vl && vv != vr && find_halfedge(vv, v1).is_valid()) return false;
  }
  return true;
}

void EditableMesh::adjust_outgoing_halfedge(Vertex v) {
  for (Halfedge h : outgoing_halfedges(v)) {
    if (is_boundary(h)) vertex_halfedge_[v.idx()] = h;
  }
}

void EditableMesh::collapse(Halfedge h) {
  assert(is_collapse_ok(h));
  const Halfedge h1 = prev(h);
  const Halfedge o0 = opposite(h), o1 = next(o0);
  remove_edge_helper(h);
  if (next(next(h1)) == h1) remove_loop_helper(h1);
  if (next(next(o1)) == o1) remove_loop_helper(o1);
}

void EditableMesh::remove_edge_helper(Halfedge h) {
  const Halfedge hn = next(h), hp = prev(h);
  const Halfedge o = opposite(h), on = next(o), op = prev(o);
  const Face fh = face(h), fo = face(o);
  const Vertex vh = to_vertex(h), vo = to_vertex(o);
  for (Halfedge hc : outgoing_halfedges(vo)) to_vertex_[opposite(hc).idx()] = vh;
  set_next(hp, hn);
  set_next(op, on);
  if (fh.is_valid()) face_halfedge_[fh.idx()] = hn;
  if (fo.is_valid()) face_halfedge_[fo.idx()] = on;
  if (halfedge(vh) == o) vertex_halfedge_[vh.idx()] = hn;
  adjust_outgoing_halfedge(vh);
  vertex_halfedge_[vo.idx()] = Halfedge();
  vertex_deleted_[vo.idx()] = 1;
  edge_deleted_[edge(h).idx()] = 1;
}

void EditableMesh::remove_loop_helper(Halfedge h) {
  const Halfedge h0 = h, h1 = next(h0);
  const Halfedge o0 = opposite(h0), o1 = opposite(h1);
  const Vertex v0 = to_vertex(h0), v1 = to_vertex(h1);
  const Face fh = face(h0), fo = face(o0);
  set_next(h1, next(o0));
  set_next(prev(o0), h1);
  face_[h1.idx()] = fo;
  vertex_halfedge_[v0.idx()] = h1;
  adjust_outgoing_halfedge(v0);
  vertex_halfedge_[v1.idx()] = o1;
  adjust_outgoing_halfedge(v1);
  if (fo.is_valid() && face_halfedge_[fo.idx()] == o0) face_halfedge_[fo.idx()] = h1;
  if (fh.is_valid()) {
    face_deleted_[fh.idx()] = 1;
    --live_faces_;
  }
  edge_deleted_[edge(h0).idx()] = 1;
}

bool EditableMesh::is_flip_ok(Edge e) const {
  if (is_boundary(e)) return false;
  const Halfedge h0 = halfedge(e, 0), h1 = halfedge(e, 1);
  const Vertex a = to_vertex(next(h0)), b = to_vertex(next(h1));
  if (a == b) return false;
  return !find_halfedge(a, b).is_valid();
}

// pmp-library's SurfaceMesh::flip.
void EditableMesh::flip(Edge e) {
  const Halfedge a0 = halfedge(e, 0), b0 = halfedge(e, 1);
  const Halfedge a1 = next(a0), a2 = next(a1);
  const Halfedge b1 = next(b0), b2 = next(b1);
  const Vertex va0 = to_vertex(a0), va1 = to_vertex(a1);
  const Vertex vb0 = to_vertex(b0), vb1 = to_vertex(b1);
  const Face fa = face(a0), fb = face(b0);
  to_vertex_[a0.idx()] = va1;
  to_vertex_[b0.idx()] = vb1;
  set_next(a0, a2);
  set_next(a2, b1);
  set_next(b1, a0);
  set_next(b0, b2);
  set_next(b2, a1);
  set_next(a1, b0);
  face_[a1.idx()] = fb;
  face_[b1.idx()] = fa;
  face_halfedge_[fa.idx()] = a0;
  face_halfedge_[fb.idx()] = b0;
  if (halfedge(va0) == b0) vertex_halfedge_[va0.idx()] = a1;
  if (halfedge(vb0) == a0) vertex_halfedge_[vb0.idx()] = b1;
}

EditableMesh::Compacted EditableMesh::compact() const {
  Compacted out;
  out.new_vertex.assign(n_vertices(), kInvalidIndex);
  for (std::size_t v = 0; v < n_vertices(); ++v) {
    if (!vertex_deleted_[v] && vertex_halfedge_[v].is_valid()) {
      out.new_vertex[v] = out.n_vertices++;
    }
  }
  out.triangles.reserve(live_faces_);
  for (std::size_t f = 0; f < face_halfedge_.size(); ++f) {
    if (face_deleted_[f]) continue;
    const auto [a, b, c] = face_vertices(Face(Index(f)));  // face_halfedge_ is kept valid
    out.triangles.push_back(
        {out.new_vertex[a.idx()], out.new_vertex[b.idx()], out.new_vertex[c.idx()]});
  }
  return out;
}

}  // namespace reliefseg
