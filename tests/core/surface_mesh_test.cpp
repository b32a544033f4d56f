#include "reliefseg/core/surface_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

TEST(SurfaceMesh, ClosedSurfacesHaveTheirEulerCharacteristic) {
  const SurfaceMesh sphere = make_sphere(3);
  test::expect_valid_connectivity(sphere);
  EXPECT_EQ(test::euler_characteristic(sphere), 2);
  const SurfaceMesh torus = make_torus();
  test::expect_valid_connectivity(torus);
  EXPECT_EQ(test::euler_characteristic(torus), 0);
  for (Halfedge h : torus.halfedges()) EXPECT_FALSE(torus.is_boundary(h));
}

TEST(SurfaceMesh, OpenSurfacesHaveBoundaryHalfedges) {
  const SurfaceMesh plane = make_plane({.nx = 5, .ny = 4});
  test::expect_valid_connectivity(plane);
  EXPECT_EQ(test::euler_characteristic(plane), 1);
  std::size_t boundary = 0;
  for (Halfedge h : plane.halfedges()) boundary += plane.is_boundary(h);
  EXPECT_EQ(boundary, 2u * (5 + 4));
  const SurfaceMesh cylinder = make_cylinder({.around = 12, .along = 3});
  test::expect_valid_connectivity(cylinder);
  EXPECT_EQ(test::euler_characteristic(cylinder), 0);
}

TEST(SurfaceMesh, OneRingIsOrderedAroundInteriorAndBoundaryVertices) {
  const SurfaceMesh mesh = make_plane({.nx = 6, .ny = 6, .jitter = 0.2});
  for (Vertex v : mesh.vertices()) {
    const std::vector<Vertex> ring = mesh.one_ring(v);
    ASSERT_EQ(ring.size(), mesh.valence(v));
    const std::size_t pairs = mesh.is_boundary(v) ? ring.size() - 1 : ring.size();
    for (std::size_t i = 0; i < pairs; ++i) {
      // Consecutive neighbours are joined by an edge: they share a face with v.
      EXPECT_TRUE(mesh.find_halfedge(ring[i], ring[(i + 1) % ring.size()]).is_valid() ||
                  mesh.find_halfedge(ring[(i + 1) % ring.size()], ring[i]).is_valid());
    }
    // Counter-clockwise seen from +z: the signed turn between consecutive neighbours is positive.
    for (std::size_t i = 0; i < pairs; ++i) {
      const Vec3 a = mesh.position(ring[i]) - mesh.position(v);
      const Vec3 b = mesh.position(ring[(i + 1) % ring.size()]) - mesh.position(v);
      EXPECT_GT(a.cross(b).z(), 0);
    }
    EXPECT_EQ(mesh.incident_faces(v).size(), mesh.is_boundary(v) ? ring.size() - 1 : ring.size());
  }
}

TEST(SurfaceMesh, ValencesSumToTwiceTheEdges) {
  const SurfaceMesh mesh = make_sphere(2);
  std::size_t sum = 0;
  for (Vertex v : mesh.vertices()) sum += mesh.valence(v);
  EXPECT_EQ(sum, 2 * mesh.n_edges());
}

TEST(SurfaceMesh, FaceNeighboursAreMutual) {
  const SurfaceMesh mesh = make_plane({.nx = 3, .ny = 3});
  int boundary = 0;
  for (Face f : mesh.faces()) {
    for (Face g : mesh.face_neighbours(f)) {
      if (!g.is_valid()) {
        ++boundary;
        continue;
      }
      const auto back = mesh.face_neighbours(g);
      EXPECT_NE(std::find(back.begin(), back.end(), f), back.end());
    }
  }
  EXPECT_EQ(boundary, 12);
}

TEST(SurfaceMesh, ElementDataIsSizedFromTheMesh) {
  const SurfaceMesh mesh = make_sphere(1);
  const FaceData<int> labels(mesh, 7);
  EXPECT_EQ(labels.size(), mesh.n_faces());
  EXPECT_EQ(labels[Face(3)], 7);
  EXPECT_EQ(HalfedgeData<char>(mesh).size(), mesh.n_halfedges());
}

}  // namespace
}  // namespace reliefseg
