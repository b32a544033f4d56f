#pragma once

#include <array>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// A triangle mesh that can be edited: edge split, collapse and flip (the pmp-library's
/// operations and their conditions, NOTICE.md), with elements marked deleted until `compact`.
/// SurfaceMesh stays immutable after build_mesh; an algorithm that edits (the feature-sensitive
/// remeshing, parts/fs_remeshing.h) works on this copy, which navigates as a SurfaceMesh does
/// (the same arrays, so its accessors are reused), and builds a SurfaceMesh at the end. Deleted
/// elements keep their ids, so loops over ids must skip them. Other per-vertex data lives with the
/// caller, indexed by vertex id; `add_vertex` appends one.
class EditableMesh : private SurfaceMesh {
 public:
  explicit EditableMesh(const SurfaceMesh& mesh);

  using SurfaceMesh::edge;
  using SurfaceMesh::face;
  using SurfaceMesh::face_vertices;
  using SurfaceMesh::find_halfedge;
  using SurfaceMesh::from_vertex;
  using SurfaceMesh::halfedge;
  using SurfaceMesh::is_boundary;
  using SurfaceMesh::n_edges;
  using SurfaceMesh::n_vertices;
  using SurfaceMesh::next;
  using SurfaceMesh::opposite;
  using SurfaceMesh::outgoing_halfedges;
  using SurfaceMesh::position;
  using SurfaceMesh::to_vertex;
  using SurfaceMesh::valence;

  std::size_t n_live_faces() const { return live_faces_; }
  bool is_deleted(Vertex v) const { return vertex_deleted_[v.idx()]; }
  bool is_deleted(Edge e) const { return edge_deleted_[e.idx()]; }

  /// A new isolated vertex, id n_vertices() before the call.
  Vertex add_vertex();
  /// Splits edge e at the isolated vertex v: the one or two faces beside it become two each.
  void split(Edge e, Vertex v);
  /// Whether collapsing h (its from-vertex merged into its to-vertex) keeps the mesh manifold:
  /// the link condition, no face left with two boundary edges, no interior edge joining two
  /// boundary vertices, no interior vertex left with valence 2.
  bool is_collapse_ok(Halfedge h) const;
  /// Removes from_vertex(h), moving its edges to to_vertex(h); requires is_collapse_ok.
  void collapse(Halfedge h);
  /// Whether the interior edge e can be flipped without joining vertices already joined.
  bool is_flip_ok(Edge e) const;
  /// Replaces e by the other diagonal of its two triangles; requires is_flip_ok.
  void flip(Edge e);

  /// The live faces as vertex triples in compacted vertex ids, and for each old vertex its new
  /// id (kInvalidIndex for deleted ones), in the order of the old ids.
  struct Compacted {
    std::vector<std::array<Index, 3>> triangles;
    std::vector<Index> new_vertex;
    Index n_vertices = 0;
  };
  Compacted compact() const;

 private:
  Halfedge new_edge(Vertex from, Vertex to);
  Face new_face(Halfedge h);
  void set_next(Halfedge h, Halfedge n) {
    next_[h.idx()] = n;
    prev_[n.idx()] = h;
  }
  void adjust_outgoing_halfedge(Vertex v);
  void remove_edge_helper(Halfedge h);
  void remove_loop_helper(Halfedge h);

  std::vector<char> vertex_deleted_;
  std::vector<char> edge_deleted_;
  std::vector<char> face_deleted_;
  std::size_t live_faces_ = 0;
};

}  // namespace reliefseg
