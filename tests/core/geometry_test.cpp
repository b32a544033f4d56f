#include "reliefseg/core/geometry.h"

#include <gtest/gtest.h>

#include <numbers>

#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

TEST(Geometry, SphereAreaAndNormalsMatchTheAnalyticSphere) {
  const double radius = 2.0;
  const SurfaceMesh sphere = make_sphere(5, radius);
  double area = 0;
  for (double a : face_areas(sphere).raw()) area += a;
  // Inscribed polyhedron: slightly less than 4 pi r^2 (0.05% at 5 subdivisions).
  const double exact = 4 * std::numbers::pi * radius * radius;
  EXPECT_LT(area, exact);
  EXPECT_NEAR(area, exact, 1e-3 * exact);
  for (NormalWeighting w : {NormalWeighting::Angle, NormalWeighting::Area}) {
    const VertexData<Vec3> normals = vertex_normals(sphere, w);
    for (Vertex v : sphere.vertices()) {
      ASSERT_NEAR(normals[v].norm(), 1.0, 1e-12);
      ASSERT_GT(normals[v].dot(sphere.position(v).normalized()),
                std::cos(0.2 * std::numbers::pi / 180));
    }
  }
  for (Face f : sphere.faces()) {
    const auto [a, b, c] = sphere.face_vertices(f);
    const Vec3 centre = (sphere.position(a) + sphere.position(b) + sphere.position(c)) / 3;
    ASSERT_GT(face_normal(sphere, f).dot(centre.normalized()), 0.999);
  }
}

TEST(Geometry, NearestOnSegmentProjectsAndClampsToTheEnds) {
  const Vec3 a(0, 0, 0), b(2, 0, 0);
  const auto gap = [&](const Vec3& p, const Vec3& from, const Vec3& to, const Vec3& expected) {
    return (nearest_on_segment(p, from, to) - expected).norm();
  };
  EXPECT_LT(gap(Vec3(0.5, 1, 0), a, b, Vec3(0.5, 0, 0)), 1e-12);
  EXPECT_LT(gap(Vec3(-1, 1, 0), a, b, a), 1e-12);
  EXPECT_LT(gap(Vec3(3, 0, 1), a, b, b), 1e-12);
  EXPECT_LT(gap(Vec3(1, 1, 1), a, a, a), 1e-12);  // a degenerate segment
}

TEST(Geometry, PlaneMeasures) {
  const SurfaceMesh plane = make_plane({.nx = 10, .ny = 5, .width = 2.0, .height = 1.0});
  double area = 0;
  for (double a : face_areas(plane).raw()) area += a;
  EXPECT_NEAR(area, 2.0, 1e-12);
  for (const Vec3& n : vertex_normals(plane).raw()) EXPECT_NEAR(n.z(), 1.0, 1e-12);
  const Eigen::AlignedBox3d box = bounding_box(plane);
  EXPECT_NEAR((box.max() - Vec3(2, 1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(box.min().norm(), 0, 1e-12);
  // 10 x 5 cells of 0.2: 60 edges along x, 55 along y and 50 diagonals.
  const double axis = 0.2, diagonal = 0.2 * std::sqrt(2.0);
  const double expected = (10 * 6 * axis + 11 * 5 * axis + 50 * diagonal) / (60 + 55 + 50);
  EXPECT_NEAR(mean_edge_length(plane), expected, 1e-12);
}

TEST(Geometry, AngleWeightingIgnoresTriangulation) {
  // The corner of a cube (three unit squares). Corner 0 gets both triangles of the z and x
  // squares but one of the y square: the angle-weighted normal is still the diagonal, the
  // area-weighted one tilts away from y (Thürmer & Wüthrich's point).
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 1, 1}, {0, 0, 1}, {1, 0, 1}};
  const std::vector<std::array<Index, 3>> triangles = {{0, 3, 2}, {0, 2, 1}, {0, 5, 4},
                                                       {0, 4, 3}, {0, 1, 5}, {1, 6, 5}};
  const SurfaceMesh corner = make_mesh(points, triangles);
  const Vec3 angle = vertex_normals(corner, NormalWeighting::Angle)[Vertex(0)];
  EXPECT_NEAR((angle + Vec3(1, 1, 1).normalized()).norm(), 0, 1e-12);
  const Vec3 area = vertex_normals(corner, NormalWeighting::Area)[Vertex(0)];
  EXPECT_NEAR((area + Vec3(1, 0.5, 1).normalized()).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace reliefseg
