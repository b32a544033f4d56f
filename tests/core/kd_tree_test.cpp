#include "reliefseg/core/kd_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

TEST(VertexKdTree, AgreesWithBruteForce) {
  const SurfaceMesh mesh = make_sphere(3);
  const VertexKdTree tree(mesh);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-1.2, 1.2);
  for (int q = 0; q < 50; ++q) {
    const Vec3 p(coordinate(random), coordinate(random), coordinate(random));
    std::vector<double> all;
    for (Vertex v : mesh.vertices()) all.push_back((mesh.position(v) - p).norm());
    std::vector<double> sorted = all;
    std::sort(sorted.begin(), sorted.end());

    EXPECT_DOUBLE_EQ(tree.nearest(p).distance, sorted[0]);
    const auto knn = tree.k_nearest(p, 8);
    ASSERT_EQ(knn.size(), 8u);
    for (int i = 0; i < 8; ++i) {
      EXPECT_NEAR(knn[i].distance, sorted[i], 1e-12);
      EXPECT_NEAR(all[knn[i].vertex.idx()], knn[i].distance, 1e-12);
    }
    const double radius = 0.3;
    const auto ball = tree.within_radius(p, radius);
    EXPECT_EQ(ball.size(), std::size_t(std::count_if(all.begin(), all.end(),
                                                     [&](double d) { return d <= radius; })));
    EXPECT_TRUE(std::is_sorted(ball.begin(), ball.end(),
                               [](auto& a, auto& b) { return a.distance < b.distance; }));
  }
}

TEST(VertexKdTree, AsksForMoreNeighboursThanVertices) {
  const SurfaceMesh mesh = make_sphere(0);
  EXPECT_EQ(VertexKdTree(mesh).k_nearest(Vec3::Zero(), 100).size(), 12u);
}

}  // namespace
}  // namespace reliefseg
