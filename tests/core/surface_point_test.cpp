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

TEST(SurfacePoint, InterpolationReproducesLinearFields) {
  // A linear function of position, sampled at the vertices, is exact anywhere on a plane mesh
  // (a vector field too), and every corner weight counts.
  const SurfaceMesh mesh = make_plane({.nx = 7, .ny = 5, .jitter = 0.3});
  const auto f = [](const Vec3& p) { return 2 * p.x() - 3 * p.y() + 1; };
  VertexData<double> values(mesh.n_vertices());
  VertexData<Vec3> vectors(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) {
    values[v] = f(mesh.position(v));
    vectors[v] = Vec3(f(mesh.position(v)), -f(mesh.position(v)), 4);
  }
  for (Face face : mesh.faces()) {
    for (const Vec3& bary : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0.2, 0.3, 0.5)}) {
      const SurfacePoint point{face, bary};
      const double expected = f(position(mesh, point));
      EXPECT_NEAR(interpolate(mesh, values, point), expected, 1e-12);
      EXPECT_NEAR((interpolate(mesh, vectors, point) - Vec3(expected, -expected, 4)).norm(), 0,
                  1e-12);
    }
  }
  // The position is the interpolated vertex positions.
  const SurfacePoint point{Face(3), Vec3(0.6, 0.1, 0.3)};
  EXPECT_EQ(position(mesh, point), interpolate(mesh, mesh.positions(), point));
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
