#include "reliefseg/core/topology.h"

#include <gtest/gtest.h>

#include <random>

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

TEST(Topology, LabelRegionsOfRandomLabelsAreTheirFloodFillsInVertexOrder) {
  // Random labels on a grid make regions of every shape (spirals, trees, single vertices):
  // each must be what a flood fill from its first vertex reaches, numbered in that order.
  const SurfaceMesh plane = make_plane({.nx = 40, .ny = 40});
  std::mt19937 random(3);
  std::vector<int> labels;
  for (std::size_t i = 0; i < plane.n_vertices(); ++i) labels.push_back(int(random() % 2));
  const Regions regions = label_regions(plane, labels);
  VertexData<Index> expected(plane, kInvalidIndex);
  Index count = 0;
  for (Vertex seed : plane.vertices()) {
    if (expected[seed] != kInvalidIndex) continue;
    std::vector<Vertex> stack{seed};
    expected[seed] = count;
    while (!stack.empty()) {
      const Vertex v = stack.back();
      stack.pop_back();
      for (Halfedge h : plane.outgoing_halfedges(v)) {
        const Vertex w = plane.to_vertex(h);
        if (expected[w] != kInvalidIndex || labels[w.idx()] != labels[v.idx()]) continue;
        expected[w] = count;
        stack.push_back(w);
      }
    }
    ++count;
  }
  EXPECT_GT(count, 100u);
  EXPECT_EQ(regions.count, count);
  EXPECT_EQ(regions.vertex_region.raw(), expected.raw());
}

TEST(Topology, FaceRegionsSplitAtLabelChangesAndFollowTheFaceOrder) {
  const SurfaceMesh plane = make_plane({.nx = 10, .ny = 10});
  // A disc of faces labelled 1 inside a ring labelled 0, and a corner labelled 1 apart from
  // it: three regions, ids in the order of each region's first face.
  std::vector<int> labels;
  for (Face f : plane.faces()) {
    const auto [a, b, c] = plane.face_vertices(f);
    const Vec3 centroid = (plane.position(a) + plane.position(b) + plane.position(c)) / 3;
    labels.push_back((centroid - Vec3(0.5, 0.5, 0)).norm() < 0.25 ||
                     (centroid.x() > 0.85 && centroid.y() > 0.85));
  }
  const FaceRegions regions = label_face_regions(plane, labels);
  EXPECT_EQ(regions.count, 3u);
  Index seen = 0;  // ids first met in face order count up
  for (Face f : plane.faces()) {
    if (regions.face_region[f] == seen) ++seen;
    EXPECT_LT(regions.face_region[f], seen);
    for (Face g : plane.face_neighbours(f)) {
      if (!g.is_valid()) continue;
      EXPECT_EQ(regions.face_region[f] == regions.face_region[g],
                labels[f.idx()] == labels[g.idx()]);
    }
  }
  EXPECT_THROW(label_face_regions(plane, std::vector<int>{0}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
