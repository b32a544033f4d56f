#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <compare>
#include <cstdint>
#include <limits>
#include <vector>

namespace reliefseg {

using Vec3 = Eigen::Vector3d;
using Index = std::uint32_t;
inline constexpr Index kInvalidIndex = std::numeric_limits<Index>::max();

/// A typed index of a mesh element; default-constructed handles are invalid.
template <class Tag>
class Handle {
 public:
  constexpr Handle() = default;
  constexpr explicit Handle(Index idx) : idx_(idx) {}
  constexpr Index idx() const { return idx_; }
  constexpr bool is_valid() const { return idx_ != kInvalidIndex; }
  constexpr auto operator<=>(const Handle&) const = default;

 private:
  Index idx_ = kInvalidIndex;
};

using Vertex = Handle<struct VertexTag>;
using Halfedge = Handle<struct HalfedgeTag>;
using Edge = Handle<struct EdgeTag>;
using Face = Handle<struct FaceTag>;

class SurfaceMesh;

/// One value per element of a kind, indexed by its handle (geometry-central's `VertexData<T>`).
/// Sized when made from a mesh; it does not follow later changes of the mesh.
template <class H, class T>
class ElementData {
 public:
  ElementData() = default;
  explicit ElementData(std::size_t n, const T& value = T()) : data_(n, value) {}
  ElementData(const SurfaceMesh& mesh, const T& value = T());

  T& operator[](H h) { return data_[h.idx()]; }
  const T& operator[](H h) const { return data_[h.idx()]; }
  std::size_t size() const { return data_.size(); }
  std::vector<T>& raw() & { return data_; }
  const std::vector<T>& raw() const& { return data_; }
  /// Moves the values out of a temporary, so `for (x : f().raw())` does not dangle.
  std::vector<T> raw() && { return std::move(data_); }

 private:
  std::vector<T> data_;
};

template <class T>
using VertexData = ElementData<Vertex, T>;
template <class T>
using HalfedgeData = ElementData<Halfedge, T>;
template <class T>
using EdgeData = ElementData<Edge, T>;
template <class T>
using FaceData = ElementData<Face, T>;

/// The handles 0..n-1 of one element kind, for range-for loops.
template <class H>
class HandleRange {
 public:
  class Iterator {
   public:
    explicit Iterator(Index i) : i_(i) {}
    H operator*() const { return H(i_); }
    Iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator==(const Iterator&) const = default;

   private:
    Index i_;
  };
  explicit HandleRange(Index n) : n_(n) {}
  Iterator begin() const { return Iterator(0); }
  Iterator end() const { return Iterator(n_); }

 private:
  Index n_;
};

/// The outgoing halfedges of a vertex in counter-clockwise order (seen from the side the face
/// normals point to). For a boundary vertex the first is the interior halfedge after the gap
/// and the last is the outgoing boundary halfedge, so consecutive halfedges share a face.
class VertexHalfedgeRange {
 public:
  class Iterator {
   public:
    Iterator(const SurfaceMesh* mesh, Halfedge h, bool done)
        : mesh_(mesh), start_(h), h_(h), done_(done) {}
    Halfedge operator*() const { return h_; }
    Iterator& operator++();
    bool operator==(const Iterator& o) const { return done_ == o.done_ && (done_ || h_ == o.h_); }

   private:
    const SurfaceMesh* mesh_;
    Halfedge start_;
    Halfedge h_;
    bool done_;
  };
  VertexHalfedgeRange(const SurfaceMesh* mesh, Halfedge start) : mesh_(mesh), start_(start) {}
  Iterator begin() const { return Iterator(mesh_, start_, !start_.is_valid()); }
  Iterator end() const { return Iterator(mesh_, start_, true); }

 private:
  const SurfaceMesh* mesh_;
  Halfedge start_;
};

class EditableMesh;
namespace detail {
struct MeshAssembler;
}  // namespace detail

/// Index-based halfedge triangle mesh with boundary (the pmp-library layout): edge e owns the
/// halfedges 2e and 2e+1, boundary halfedges have no face, and the halfedge of a boundary vertex
/// is its outgoing boundary halfedge. Vertices and faces keep the order they were built in.
/// Meshes are built by `build_mesh` (core/mesh_builder.h), which validates and repairs input.
class SurfaceMesh {
 public:
  std::size_t n_vertices() const { return vertex_halfedge_.size(); }
  std::size_t n_halfedges() const { return to_vertex_.size(); }
  std::size_t n_edges() const { return to_vertex_.size() / 2; }
  std::size_t n_faces() const { return face_halfedge_.size(); }

  HandleRange<Vertex> vertices() const { return HandleRange<Vertex>(Index(n_vertices())); }
  HandleRange<Halfedge> halfedges() const { return HandleRange<Halfedge>(Index(n_halfedges())); }
  HandleRange<Edge> edges() const { return HandleRange<Edge>(Index(n_edges())); }
  HandleRange<Face> faces() const { return HandleRange<Face>(Index(n_faces())); }

  // Connectivity.
  Halfedge halfedge(Vertex v) const { return vertex_halfedge_[v.idx()]; }
  Halfedge halfedge(Face f) const { return face_halfedge_[f.idx()]; }
  Halfedge halfedge(Edge e, int i) const { return Halfedge(2 * e.idx() + Index(i)); }
  Vertex to_vertex(Halfedge h) const { return to_vertex_[h.idx()]; }
  Vertex from_vertex(Halfedge h) const { return to_vertex(opposite(h)); }
  Halfedge next(Halfedge h) const { return next_[h.idx()]; }
  Halfedge prev(Halfedge h) const { return prev_[h.idx()]; }
  Halfedge opposite(Halfedge h) const { return Halfedge(h.idx() ^ 1U); }
  Edge edge(Halfedge h) const { return Edge(h.idx() >> 1); }
  Face face(Halfedge h) const { return face_[h.idx()]; }
  /// The next outgoing halfedge of the same vertex in counter-clockwise order.
  Halfedge ccw_rotated(Halfedge h) const { return opposite(prev(h)); }

  bool is_boundary(Halfedge h) const { return !face(h).is_valid(); }
  bool is_boundary(Edge e) const {
    return is_boundary(halfedge(e, 0)) || is_boundary(halfedge(e, 1));
  }
  bool is_boundary(Vertex v) const {
    const Halfedge h = halfedge(v);
    return h.is_valid() && is_boundary(h);
  }
  bool is_isolated(Vertex v) const { return !halfedge(v).is_valid(); }

  /// Outgoing halfedges of v in counter-clockwise order (see VertexHalfedgeRange).
  VertexHalfedgeRange outgoing_halfedges(Vertex v) const;
  /// The ordered one-ring of v: the ends of its outgoing halfedges.
  std::vector<Vertex> one_ring(Vertex v) const;
  /// Faces incident to v in counter-clockwise order.
  std::vector<Face> incident_faces(Vertex v) const;
  /// The three vertices of f in its winding order.
  std::array<Vertex, 3> face_vertices(Face f) const {
    const Halfedge h0 = halfedge(f);
    const Halfedge h1 = next(h0);
    return {from_vertex(h0), to_vertex(h0), to_vertex(h1)};
  }
  /// The three faces across the edges of f (invalid across the boundary), in winding order.
  std::array<Face, 3> face_neighbours(Face f) const {
    const Halfedge h0 = halfedge(f);
    const Halfedge h1 = next(h0);
    const Halfedge h2 = next(h1);
    return {face(opposite(h0)), face(opposite(h1)), face(opposite(h2))};
  }
  /// The halfedge from a to b, or an invalid handle.
  Halfedge find_halfedge(Vertex a, Vertex b) const;
  Index valence(Vertex v) const;

  // Geometry.
  const Vec3& position(Vertex v) const { return positions_[v]; }
  Vec3& position(Vertex v) { return positions_[v]; }
  const VertexData<Vec3>& positions() const { return positions_; }
  VertexData<Vec3>& positions() { return positions_; }

 private:
  friend struct detail::MeshAssembler;
  friend class EditableMesh;  // an editable copy (core/editable_mesh.h)

  std::vector<Vertex> to_vertex_;
  std::vector<Halfedge> next_;
  std::vector<Halfedge> prev_;
  std::vector<Face> face_;
  std::vector<Halfedge> vertex_halfedge_;
  std::vector<Halfedge> face_halfedge_;
  VertexData<Vec3> positions_;
};

template <class H>
inline std::size_t n_elements(const SurfaceMesh& mesh);
template <>
inline std::size_t n_elements<Vertex>(const SurfaceMesh& mesh) {
  return mesh.n_vertices();
}
template <>
inline std::size_t n_elements<Halfedge>(const SurfaceMesh& mesh) {
  return mesh.n_halfedges();
}
template <>
inline std::size_t n_elements<Edge>(const SurfaceMesh& mesh) {
  return mesh.n_edges();
}
template <>
inline std::size_t n_elements<Face>(const SurfaceMesh& mesh) {
  return mesh.n_faces();
}

template <class H, class T>
ElementData<H, T>::ElementData(const SurfaceMesh& mesh, const T& value)
    : data_(n_elements<H>(mesh), value) {}

inline VertexHalfedgeRange::Iterator& VertexHalfedgeRange::Iterator::operator++() {
  h_ = mesh_->ccw_rotated(h_);
  done_ = h_ == start_;
  return *this;
}

}  // namespace reliefseg
