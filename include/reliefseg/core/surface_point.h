#pragma once

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// A point on the surface: a face and barycentric coordinates with respect to its vertices in
/// winding order (`SurfaceMesh::face_vertices`). Coordinates sum to 1 and are non-negative for
/// points inside the face.
struct SurfacePoint {
  Face face;
  Vec3 bary = Vec3(1, 0, 0);
};

/// A per-vertex value interpolated linearly at a surface point: the barycentric combination of
/// its face's corner values.
template <typename T>
T interpolate(const SurfaceMesh& mesh, const VertexData<T>& values, const SurfacePoint& point) {
  const auto [a, b, c] = mesh.face_vertices(point.face);
  return T(point.bary[0] * values[a] + point.bary[1] * values[b] + point.bary[2] * values[c]);
}

/// The point in R^3.
Vec3 position(const SurfaceMesh& mesh, const SurfacePoint& point);

/// The corner of the point's face with the largest barycentric coordinate.
Vertex nearest_vertex(const SurfaceMesh& mesh, const SurfacePoint& point);
/// The surface point at vertex v, in one of its faces; invalid face for an isolated vertex.
SurfacePoint surface_point(const SurfaceMesh& mesh, Vertex v);

/// Barycentric coordinates of p projected into the plane of triangle (a, b, c); (1/3, 1/3, 1/3)
/// for a degenerate triangle.
Vec3 barycentric_coordinates(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace reliefseg
