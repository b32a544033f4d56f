#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <span>
#include <string_view>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// Unit normal of f from its winding; the zero vector for a degenerate face.
Vec3 face_normal(const SurfaceMesh& mesh, Face f);
/// Area of f.
double face_area(const SurfaceMesh& mesh, Face f);
/// Centroid of f (the mean of its corners).
Vec3 face_centroid(const SurfaceMesh& mesh, Face f);
FaceData<Vec3> face_normals(const SurfaceMesh& mesh);
FaceData<double> face_areas(const SurfaceMesh& mesh);
/// Total area of the faces.
double surface_area(const SurfaceMesh& mesh);

/// How face normals are weighted into vertex normals.
enum class NormalWeighting {
  Angle,  ///< by the face's interior angle at the vertex (Thürmer & Wüthrich)
  Area,   ///< by face area: the normalised sum of the faces' cross products
};

/// Unit vertex normals; a vertex whose faces are all degenerate (or none) gets the zero vector.
VertexData<Vec3> vertex_normals(const SurfaceMesh& mesh,
                                NormalWeighting weighting = NormalWeighting::Angle);

/// Per vertex, a third of its faces' areas (its barycentric cell).
VertexData<double> vertex_areas(const SurfaceMesh& mesh);
/// The point of segment ab nearest p (a when the segment is degenerate).
inline Vec3 nearest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  return a + std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0) * ab;
}

/// Euclidean length of an edge.
inline double edge_length(const SurfaceMesh& mesh, Edge e) {
  return (mesh.position(mesh.to_vertex(mesh.halfedge(e, 0))) -
          mesh.position(mesh.to_vertex(mesh.halfedge(e, 1))))
      .norm();
}
/// Euclidean length of every edge.
EdgeData<double> edge_lengths(const SurfaceMesh& mesh);
/// Checks caller-given edge lengths: one per edge, finite and non-negative.
/// \throw InvalidInput naming `who` and the first bad edge.
void check_edge_lengths(const SurfaceMesh& mesh, const EdgeData<double>& lengths,
                        std::string_view who);
/// Mean Euclidean edge length; 0 for a mesh without edges.
double mean_edge_length(const SurfaceMesh& mesh);
/// The same over the connected components holding a vertex of `near` (every edge when `near`
/// is empty): the scale of the part a job works on, whatever else the scan holds.
double mean_edge_length(const SurfaceMesh& mesh, std::span<const Vertex> near);
/// Axis-aligned bounding box of the vertices (empty for a mesh without vertices).
Eigen::AlignedBox3d bounding_box(const SurfaceMesh& mesh);

}  // namespace reliefseg
