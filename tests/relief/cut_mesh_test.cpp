#include "reliefseg/relief/cut_mesh.h"

#include <gtest/gtest.h>

#include <numbers>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

double area(const SurfaceMesh& mesh) {
  double total = 0;
  for (double a : face_areas(mesh).raw()) total += a;
  return total;
}

TEST(CutMesh, SplitsAPlaneAlongAStraightLine) {
  const SurfaceMesh plane = make_plane({.nx = 30, .ny = 30, .jitter = 0.3});
  VertexData<double> field(plane.n_vertices());
  for (Vertex v : plane.vertices()) field[v] = plane.position(v).x() - 0.4321;
  const CutMeshes cut = cut_along_zero_set(plane, field);
  test::expect_valid_connectivity(cut.relief.mesh);
  test::expect_valid_connectivity(cut.background.mesh);
  EXPECT_NEAR(area(cut.relief.mesh), 1 - 0.4321, 1e-9);
  EXPECT_NEAR(area(cut.background.mesh), 0.4321, 1e-9);
  for (Vertex v : cut.relief.mesh.vertices())
    EXPECT_GE(cut.relief.mesh.position(v).x(), 0.4321 - 1e-12);
  for (Vertex v : cut.background.mesh.vertices())
    EXPECT_LE(cut.background.mesh.position(v).x(), 0.4321 + 1e-12);
  EXPECT_EQ(connected_components(cut.relief.mesh).count, 1u);
  EXPECT_EQ(connected_components(cut.background.mesh).count, 1u);
}

TEST(CutMesh, ADiscsBoundaryIsTheCut) {
  const SurfaceMesh plane = make_plane({.nx = 60, .ny = 60, .jitter = 0.3});
  VertexData<double> field(plane.n_vertices());
  for (Vertex v : plane.vertices()) {
    field[v] = 0.3 - (plane.position(v) - Vec3(0.5, 0.5, 0)).norm();
  }
  const CutMeshes cut = cut_along_zero_set(plane, field);
  const SurfaceMesh& disc = cut.relief.mesh;
  const auto loops = boundary_loops(disc);
  ASSERT_EQ(loops.size(), 1u);
  double length = 0;
  for (Halfedge h : loops[0]) {
    const Vec3& a = disc.position(disc.from_vertex(h));
    EXPECT_NEAR((a - Vec3(0.5, 0.5, 0)).norm(), 0.3, 5e-4);  // on the circle, up to chords
    length += (disc.position(disc.to_vertex(h)) - a).norm();
  }
  EXPECT_NEAR(length, 2 * std::numbers::pi * 0.3, 0.01);
  EXPECT_NEAR(area(disc), std::numbers::pi * 0.09, 0.002);
  EXPECT_NEAR(area(disc) + area(cut.background.mesh), 1.0, 1e-9);
  EXPECT_EQ(boundary_loops(cut.background.mesh).size(), 2u);  // the square and the hole
}

TEST(CutMesh, AFieldOfOneSignLeavesTheOtherSideEmpty) {
  const SurfaceMesh plane = make_plane({.nx = 4, .ny = 4});
  const CutMeshes cut = cut_along_zero_set(plane, VertexData<double>(plane.n_vertices(), 1.0));
  EXPECT_EQ(cut.relief.mesh.n_faces(), plane.n_faces());
  EXPECT_EQ(cut.background.mesh.n_faces(), 0u);
}

TEST(CutMesh, RefusesABadField) {
  const SurfaceMesh plane = make_plane({.nx = 4, .ny = 4});
  EXPECT_THROW(cut_along_zero_set(plane, VertexData<double>(3, 1.0)), InvalidInput);
  VertexData<double> field(plane.n_vertices(), 1.0);
  field[Vertex(2)] = std::nan("");
  EXPECT_THROW(cut_along_zero_set(plane, field), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
