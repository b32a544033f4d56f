#include "reliefseg/core/dijkstra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

TEST(BoundedDijkstra, OverestimatesPlaneDistancesByAFewPercent) {
  const SurfaceMesh plane = make_plane({.nx = 60, .ny = 60, .jitter = 0.3});
  BoundedDijkstra dijkstra(plane);
  const Vertex source(30 * 61 + 30);
  const Vec3 origin = plane.position(source);
  double sum = 0, worst = 0;
  std::size_t n = 0;
  for (const Reached& r : dijkstra.run(std::array{source})) {
    const double exact = (plane.position(r.vertex) - origin).norm();
    ASSERT_GE(r.distance, exact - 1e-12);  // no path is shorter than the straight line
    if (exact < 0.1) continue;
    const double error = r.distance / exact - 1;
    sum += error;
    worst = std::max(worst, error);
    ++n;
  }
  RecordProperty("mean_relative_error", std::to_string(sum / n));
  RecordProperty("max_relative_error", std::to_string(worst));
  EXPECT_LT(sum / n, 0.08);
  EXPECT_LT(worst, 0.25);
}

TEST(BoundedDijkstra, BallsHoldExactlyTheVerticesWithinTheRadius) {
  const SurfaceMesh sphere = make_sphere(4);
  BoundedDijkstra dijkstra(sphere);
  const std::vector<Reached> all = dijkstra.run(std::array{Vertex(5)});
  ASSERT_EQ(all.size(), sphere.n_vertices());
  VertexData<double> full(sphere);
  for (const Reached& r : all) full[r.vertex] = r.distance;
  const double radius = 0.3;
  const std::vector<Reached>& ball = dijkstra.run(std::array{Vertex(5)}, radius);
  std::size_t inside = 0;
  for (Vertex v : sphere.vertices()) inside += full[v] <= radius;
  EXPECT_EQ(ball.size(), inside);
  EXPECT_TRUE(std::is_sorted(ball.begin(), ball.end(), [](const Reached& a, const Reached& b) {
    return a.distance < b.distance;
  }));
  for (const Reached& r : ball) EXPECT_DOUBLE_EQ(r.distance, full[r.vertex]);
}

TEST(BoundedDijkstra, UsesTheCallersEdgeLengths) {
  const SurfaceMesh plane = make_plane({.nx = 8, .ny = 8});
  const EdgeData<double> hops(plane, 1.0);
  BoundedDijkstra dijkstra(plane, hops);
  for (const Reached& r : dijkstra.run(std::array{Vertex(0)}, 3.0)) {
    EXPECT_EQ(r.distance, std::round(r.distance));
    EXPECT_LE(r.distance, 3.0);
  }
  // Several sources: each vertex is as far as the nearest one, and sources repeat harmlessly.
  const auto& two = dijkstra.run(std::array{Vertex(0), Vertex(80), Vertex(0)});
  EXPECT_EQ(two.size(), plane.n_vertices());
  EXPECT_EQ(std::count_if(two.begin(), two.end(), [](const Reached& r) { return r.distance == 0; }),
            2);
}

TEST(BoundedDijkstra, RefusesBadLengthsAndSources) {
  const SurfaceMesh plane = make_plane({.nx = 2, .ny = 2});
  EXPECT_THROW(BoundedDijkstra(plane, EdgeData<double>(3, 1.0)), InvalidInput);
  EdgeData<double> negative(plane, 1.0);
  negative[Edge(2)] = -1;
  EXPECT_THROW(BoundedDijkstra(plane, negative), InvalidInput);
  BoundedDijkstra dijkstra(plane);
  EXPECT_THROW(dijkstra.run(std::array{Vertex(99)}), InvalidInput);
}

TEST(BatchedBoundedDijkstra, GivesEachSourceItsOwnDijkstraBall) {
  // Scattered and neighbouring sources, a repeated one, on a jittered grid with long paths.
  const SurfaceMesh plane = make_plane({.nx = 40, .ny = 40, .jitter = 0.3});
  const double radius = 8 * mean_edge_length(plane);
  BoundedDijkstra single(plane);
  BatchedBoundedDijkstra batched(plane);
  for (const std::vector<Vertex>& sources :
       {std::vector<Vertex>{Vertex(820)},
        std::vector<Vertex>{Vertex(820), Vertex(821), Vertex(861), Vertex(779), Vertex(0),
                            Vertex(1680), Vertex(821), Vertex(40)}}) {
    batched.run(sources, radius);
    const std::span<const Index> reached = batched.reached();
    for (std::size_t lane = 0; lane < sources.size(); ++lane) {
      VertexData<double> expected(plane, std::numeric_limits<double>::infinity());
      for (const Reached& r : single.run(std::array{sources[lane]}, radius))
        expected[r.vertex] = r.distance;
      std::size_t inside = 0;
      for (std::size_t i = 0; i < reached.size(); ++i) {
        const double d = batched.distances(i)[lane];
        const double truth = expected[Vertex(reached[i])];
        if (truth <= radius)
          EXPECT_EQ(d, truth) << "lane " << lane << ", vertex " << reached[i];
        else
          EXPECT_GT(d, radius) << "lane " << lane << ", vertex " << reached[i];
        inside += d <= radius;
      }
      EXPECT_EQ(inside, single.run(std::array{sources[lane]}, radius).size());
    }
  }
}

TEST(BatchedBoundedDijkstra, RefusesBadSourcesAndRadii) {
  const SurfaceMesh plane = make_plane({.nx = 2, .ny = 2});
  BatchedBoundedDijkstra dijkstra(plane);
  EXPECT_THROW(dijkstra.run({}, 1.0), InvalidInput);
  EXPECT_THROW(dijkstra.run(std::vector<Vertex>(9, Vertex(0)), 1.0), InvalidInput);
  EXPECT_THROW(dijkstra.run(std::array{Vertex(99)}, 1.0), InvalidInput);
  EXPECT_THROW(dijkstra.run(std::array{Vertex(0)}, 0.0), InvalidInput);
  EXPECT_THROW(dijkstra.run(std::array{Vertex(0)}, std::numeric_limits<double>::infinity()),
               InvalidInput);
}

}  // namespace
}  // namespace reliefseg
