#include "reliefseg/core/surface_point.h"

#include <gtest/gtest.h>

#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

TEST(SurfacePoint, BarycentricCoordinatesRoundTrip) {
  const SurfaceMesh mesh = make_sphere(1);
  for (Face f : mesh.faces()) {
    const SurfacePoint point{f, Vec3(0.2, 0.3, 0.5)};
    const Vec3 p = position(mesh, point);
    const auto [a, b, c] = mesh.face_vertices(f);
    const Vec3 bary =
        barycentric_coordinates(p, mesh.position(a), mesh.position(b), mesh.position(c));
    EXPECT_NEAR((bary - point.bary).norm(), 0, 1e-12);
  }
}

TEST(SurfacePoint, VertexPointsSitOnTheirVertex) {
  const SurfaceMesh mesh = make_plane({.nx = 3, .ny = 3});
  for (Vertex v : mesh.vertices()) {
    const SurfacePoint point = surface_point(mesh, v);
    ASSERT_TRUE(point.face.is_valid());
    EXPECT_NEAR((position(mesh, point) - mesh.position(v)).norm(), 0, 1e-15);
    EXPECT_EQ(nearest_vertex(mesh, point), v);
  }
  const Face f(0);
  EXPECT_EQ(nearest_vertex(mesh, {f, Vec3(0.2, 0.5, 0.3)}), mesh.face_vertices(f)[1]);
}

TEST(SurfacePoint, DegenerateTriangleGivesTheCentroidWeights) {
  const Vec3 a(0, 0, 0);
  EXPECT_NEAR((barycentric_coordinates(Vec3(1, 1, 1), a, a, a) - Vec3::Constant(1.0 / 3)).norm(), 0,
              1e-15);
}

}  // namespace
}  // namespace reliefseg
