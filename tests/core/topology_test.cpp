#include "reliefseg/core/topology.h"

#include <gtest/gtest.h>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

TEST(Topology, BoundaryLoopsOfPlaneAndCylinder) {
  const SurfaceMesh plane = make_plane({.nx = 7, .ny = 3});
  const auto loops = boundary_loops(plane);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 20u);
  for (std::size_t i = 0; i < loops[0].size(); ++i) {
    EXPECT_EQ(plane.next(loops[0][i]), loops[0][(i + 1) % loops[0].size()]);
  }
  const auto cylinder_loops = boundary_loops(make_cylinder({.around = 10, .along = 4}));
  ASSERT_EQ(cylinder_loops.size(), 2u);
  EXPECT_EQ(cylinder_loops[0].size(), 10u);
  EXPECT_EQ(cylinder_loops[1].size(), 10u);
  EXPECT_TRUE(boundary_loops(make_sphere(2)).empty());
}

TEST(Topology, ConnectedComponentsOfTwoSheetsAndAnIsolatedVertex) {
  PolygonSoup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {9, 9, 9}};
  soup.add_face(std::array<Index, 3>{0, 1, 2});
  soup.add_face(std::array<Index, 3>{3, 4, 5});
  const BuiltMesh built = build_mesh(soup);
  const Components components = connected_components(built.mesh);
  EXPECT_EQ(components.count, 3u);
  EXPECT_EQ(components.vertex_component[Vertex(0)], components.vertex_component[Vertex(2)]);
  EXPECT_NE(components.vertex_component[Vertex(0)], components.vertex_component[Vertex(3)]);
  EXPECT_EQ(components.face_component[Face(1)], components.vertex_component[Vertex(4)]);
}

TEST(Topology, LabelRegionsSplitAtLabelChanges) {
  const SurfaceMesh plane = make_plane({.nx = 10, .ny = 10});
  // Three vertical stripes labelled 0, 1, 0: three regions.
  std::vector<int> labels;
  for (Vertex v : plane.vertices()) {
    const double x = plane.position(v).x();
    labels.push_back(x > 0.35 && x < 0.65);
  }
  const Regions regions = label_regions(plane, labels);
  EXPECT_EQ(regions.count, 3u);
  for (Halfedge h : plane.halfedges()) {
    const Vertex a = plane.from_vertex(h), b = plane.to_vertex(h);
    EXPECT_EQ(regions.vertex_region[a] == regions.vertex_region[b],
              labels[a.idx()] == labels[b.idx()]);
  }
  EXPECT_THROW(label_regions(plane, std::vector<int>{0}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
