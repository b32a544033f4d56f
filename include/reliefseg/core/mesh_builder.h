#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// Points and polygonal faces as read from a file, before any validation.
struct PolygonSoup {
  std::vector<Vec3> points;
  /// Face i is `indices[face_offsets[i] .. face_offsets[i + 1])`; starts as {0}.
  std::vector<std::size_t> face_offsets{0};
  std::vector<Index> indices;
  std::size_t welded_corners = 0;  ///< corners merged into shared vertices by position (STL, weld)

  std::size_t n_faces() const { return face_offsets.size() - 1; }
  std::span<const Index> face(std::size_t i) const {
    return {indices.data() + face_offsets[i], indices.data() + face_offsets[i + 1]};
  }
  void add_face(std::span<const Index> face) {
    indices.insert(indices.end(), face.begin(), face.end());
    face_offsets.push_back(indices.size());
  }
};

/// What to do with non-manifold edges (more than two faces, or two faces of the same
/// orientation) and non-manifold vertices (several fans of faces).
/// The largest coordinate magnitude a mesh may have: lengths are compared through their
/// squares, which overflow beyond about 1.3e154.
inline constexpr double kMaxCoordinate = 1e150;

enum class NonManifoldPolicy {
  Split,   ///< cut the faces apart along such edges and give each vertex fan its own vertex
  Refuse,  ///< throw InvalidInput naming the first offending edge or vertex
};

struct BuildOptions {
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
  std::string source;  ///< file or scene name that prefixes every message
};

/// What validation found and repaired. Counts refer to the input unless said otherwise.
struct MeshReport {
  std::size_t input_vertices = 0;
  std::size_t input_faces = 0;            ///< polygons as given
  std::size_t triangulated_polygons = 0;  ///< faces with more than 3 vertices, fan-triangulated
  std::size_t welded_corners = 0;         ///< STL or ReadOptions::weld: corners merged
  std::size_t degenerate_faces = 0;       ///< near-zero area (height < 1e-10 longest edge); kept
  std::size_t non_manifold_edges = 0;     ///< edges with more than two faces
  std::size_t inconsistent_edges = 0;     ///< edges whose two faces have the same orientation
  std::size_t non_manifold_vertices = 0;  ///< vertices whose faces form several fans
  std::size_t added_vertices = 0;         ///< copies made when splitting non-manifold vertices
  std::size_t isolated_vertices = 0;      ///< vertices of no face; kept
  Index first_degenerate_face = kInvalidIndex;  ///< a triangle id, for messages

  bool is_manifold() const {
    return non_manifold_edges == 0 && inconsistent_edges == 0 && non_manifold_vertices == 0;
  }
};

/// A validated mesh with the maps back to the input's ids.
struct BuiltMesh {
  SurfaceMesh mesh;
  MeshReport report;
  /// For each mesh vertex, the input vertex it comes from: the identity on the first
  /// `input_vertices` ids, then the originals of vertices added by splitting.
  std::vector<Index> input_vertex;
  /// For each mesh face (triangle), the input face it was cut from; the identity for
  /// triangle-only input.
  std::vector<Index> input_face;
};

/// Validates a soup and builds the halfedge mesh, keeping vertex and face order.
/// Polygons are fan-triangulated from their first vertex. Degenerate faces are reported and
/// kept (geometry functions give them zero weight). Non-manifold edges and vertices are split or
/// refused as `options.non_manifold` says.
/// \throw InvalidInput on NaN/Inf coordinates or any beyond kMaxCoordinate, faces with fewer than 3
/// vertices, out-of-range or
///        repeated indices, or (with NonManifoldPolicy::Refuse) a non-manifold configuration.
BuiltMesh build_mesh(PolygonSoup soup, const BuildOptions& options = {});

/// A manifold triangle mesh the library (or a test) makes itself: the remesher's levels, the
/// scene generator's primitives. Anything else is the maker's bug, not the user's input.
/// \throw std::logic_error naming `maker` and the fault, on a non-manifold or invalid result.
SurfaceMesh make_mesh(std::vector<Vec3> points, std::span<const std::array<Index, 3>> triangles,
                      std::string_view maker = "a mesh generator");

/// The same vertices and faces (same ids), every face's corners in reverse order: the surface
/// seen from its other side, every normal flipped.
SurfaceMesh reverse_orientation(const SurfaceMesh& mesh);

}  // namespace reliefseg
