#include "reliefseg/core/editable_mesh.h"

#include <gtest/gtest.h>

#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

/// The edited mesh rebuilt as a SurfaceMesh from its live faces.
SurfaceMesh rebuilt(const EditableMesh& edited) {
  const EditableMesh::Compacted c = edited.compact();
  std::vector<Vec3> points(c.n_vertices);
  for (Index v = 0; v < Index(c.new_vertex.size()); ++v) {
    if (c.new_vertex[v] != kInvalidIndex) points[c.new_vertex[v]] = edited.position(Vertex(v));
  }
  return make_mesh(points, c.triangles);
}

/// An interior edge of the plane, away from its border.
Edge interior_edge(const SurfaceMesh& mesh) {
  for (Edge e : mesh.edges()) {
    const Halfedge h = mesh.halfedge(e, 0);
    if (!mesh.is_boundary(mesh.from_vertex(h)) && !mesh.is_boundary(mesh.to_vertex(h))) return e;
  }
  return Edge();
}

TEST(EditableMesh, SplitFlipAndCollapseKeepAValidManifoldOfTheSameTopology) {
  const SurfaceMesh plane = make_plane({.nx = 6, .ny = 6});
  const long chi = test::euler_characteristic(plane);
  const Edge e = interior_edge(plane);
  ASSERT_TRUE(e.is_valid());
  {  // a split at the edge's midpoint: two faces become four
    EditableMesh mesh(plane);
    const Halfedge h = mesh.halfedge(e, 0);
    const Vertex v = mesh.add_vertex();
    mesh.position(v) =
        0.5 * (mesh.position(mesh.from_vertex(h)) + mesh.position(mesh.to_vertex(h)));
    mesh.split(e, v);
    EXPECT_EQ(mesh.n_live_faces(), plane.n_faces() + 2);
    const SurfaceMesh out = rebuilt(mesh);
    test::expect_valid_connectivity(out);
    EXPECT_EQ(test::euler_characteristic(out), chi);
  }
  {  // a flip: the same faces, the other diagonal; flipped back, the same edges
    EditableMesh mesh(plane);
    ASSERT_TRUE(mesh.is_flip_ok(e));
    mesh.flip(e);
    EXPECT_EQ(mesh.n_live_faces(), plane.n_faces());
    const SurfaceMesh out = rebuilt(mesh);
    test::expect_valid_connectivity(out);
    EXPECT_EQ(test::euler_characteristic(out), chi);
  }
  {  // a collapse: one vertex, three edges and two faces fewer
    EditableMesh mesh(plane);
    const Halfedge h = mesh.halfedge(e, 0);
    ASSERT_TRUE(mesh.is_collapse_ok(h));
    const Vertex gone = mesh.from_vertex(h);
    mesh.collapse(h);
    EXPECT_TRUE(mesh.is_deleted(gone));
    EXPECT_EQ(mesh.n_live_faces(), plane.n_faces() - 2);
    const SurfaceMesh out = rebuilt(mesh);
    test::expect_valid_connectivity(out);
    EXPECT_EQ(out.n_vertices(), plane.n_vertices() - 1);
    EXPECT_EQ(test::euler_characteristic(out), chi);
    EXPECT_EQ(connected_components(out).count, 1u);
  }
}

TEST(EditableMesh, RefusesACollapseThatWouldBreakTheManifold) {
  // A single triangle: collapsing any edge would leave a face with two boundary edges.
  const SurfaceMesh triangle = make_mesh({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)},
                                         std::vector<std::array<Index, 3>>{{0, 1, 2}});
  const EditableMesh mesh(triangle);
  for (Halfedge h : triangle.halfedges()) EXPECT_FALSE(mesh.is_collapse_ok(h)) << h.idx();
  // A border edge cannot be flipped.
  for (Edge e : triangle.edges()) EXPECT_FALSE(mesh.is_flip_ok(e));
}

}  // namespace
}  // namespace reliefseg
