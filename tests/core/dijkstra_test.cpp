#include "reliefseg/core/dijkstra.h"

#include <gtest/gtest.h>

#include <algorithm>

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

}  // namespace
}  // namespace reliefseg
