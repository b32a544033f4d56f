#include "reliefseg/relief/marked_regions.h"

#include <gtest/gtest.h>

#include "reliefseg/core/errors.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

TEST(MarkedRegions, DropsReliefRegionsWithoutASpotAndKeepsBackgroundHoles) {
  const SurfaceMesh mesh = make_plane({.nx = 30, .ny = 30});
  // Two square relief blobs; the first has a background hole in its middle.
  std::vector<int> labels(mesh.n_vertices(), 0);
  auto inside = [&](Vertex v, double x0, double x1) {
    const Vec3& p = mesh.position(v);
    return p.x() > x0 && p.x() < x1 && p.y() > 0.3 && p.y() < 0.7;
  };
  auto first = [&](Vertex v) {
    const Vec3& p = mesh.position(v);
    const bool hole = p.x() > 0.2 && p.x() < 0.3 && p.y() > 0.45 && p.y() < 0.55;
    return inside(v, 0.05, 0.45) && !hole;
  };
  Vertex in_first, in_second;
  for (Vertex v : mesh.vertices()) {
    if (first(v)) labels[v.idx()] = 1, in_first = v;
    if (inside(v, 0.55, 0.95)) labels[v.idx()] = 1, in_second = v;
  }
  const std::vector<Vertex> spots = {in_first};
  const std::vector<int> kept = keep_marked_regions(mesh, labels, spots);
  for (Vertex v : mesh.vertices()) EXPECT_EQ(kept[v.idx()], first(v) ? 1 : 0) << v.idx();
  // Marking the second blob too keeps the labels as they were.
  EXPECT_EQ(keep_marked_regions(mesh, labels, std::vector<Vertex>{in_first, in_second}), labels);
  // A spot on the background marks nothing.
  EXPECT_EQ(keep_marked_regions(mesh, labels, std::vector<Vertex>{Vertex(0)}),
            std::vector<int>(labels.size(), 0));
}

TEST(MarkedRegions, RefusesMismatchedInput) {
  const SurfaceMesh mesh = make_plane({.nx = 4, .ny = 4});
  const std::vector<Vertex> none;
  EXPECT_THROW(keep_marked_regions(mesh, std::vector<int>{0, 1}, none), InvalidInput);
  std::vector<int> labels(mesh.n_vertices(), 0);
  labels[3] = 2;
  EXPECT_THROW(keep_marked_regions(mesh, labels, none), InvalidInput);
  labels[3] = 1;
  EXPECT_THROW(keep_marked_regions(mesh, labels, std::vector<Vertex>{Vertex(10000)}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
