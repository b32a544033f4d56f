#include "reliefseg/relief/marked_regions.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(MarkedRegions, KeepsRegionsWithinTheGapOfAKeptOneTransitively) {
  // Three relief stripes across a unit plane, x in (0.10, 0.30), (0.38, 0.55) and (0.75, 0.90):
  // on the grid of spacing 1/30 the gaps between their vertices are 4/30 and 7/30 along x. A
  // spot on the first stripe.
  const SurfaceMesh mesh = make_plane({.nx = 30, .ny = 30});
  auto stripe = [&](Vertex v) {
    const double x = mesh.position(v).x();
    return x > 0.1 && x < 0.3 ? 0 : x > 0.38 && x < 0.55 ? 1 : x > 0.75 && x < 0.9 ? 2 : -1;
  };
  std::vector<int> labels(mesh.n_vertices(), 0);
  Vertex spot;
  for (Vertex v : mesh.vertices()) {
    labels[v.idx()] = stripe(v) >= 0;
    if (stripe(v) == 0) spot = v;
  }
  const std::vector<Vertex> spots = {spot};
  auto kept_stripes = [&](double gap) {
    const std::vector<int> kept = keep_marked_regions(mesh, labels, spots, gap);
    std::vector<int> count(3, 0);
    for (Vertex v : mesh.vertices()) {
      if (kept[v.idx()] == 1) {
        EXPECT_GE(stripe(v), 0) << "background became relief at " << v.idx();
        if (stripe(v) >= 0) ++count[std::size_t(stripe(v))];
      }
    }
    return std::vector<bool>{count[0] > 0, count[1] > 0, count[2] > 0};
  };
  EXPECT_EQ(kept_stripes(0), (std::vector<bool>{true, false, false}));
  EXPECT_EQ(kept_stripes(0.1), (std::vector<bool>{true, false, false}));
  EXPECT_EQ(kept_stripes(0.15), (std::vector<bool>{true, true, false}));
  EXPECT_EQ(kept_stripes(0.2), (std::vector<bool>{true, true, false}));
  // The third stripe is 7/30 from the second, which is kept, and 16/30 from the first.
  EXPECT_EQ(kept_stripes(0.25), (std::vector<bool>{true, true, true}));
  EXPECT_THROW(keep_marked_regions(mesh, labels, spots, -1), InvalidInput);
  EXPECT_THROW(keep_marked_regions(mesh, labels, spots, std::nan("")), InvalidInput);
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
