#include "reliefseg/scan/proxy_classification.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "reliefseg/synth/relief_scene.h"
#include "test_support.h"

namespace reliefseg {
namespace {

// At 5 edges a texture period the bird needs no proxy: the result is classify_relief's.
TEST(ProxyClassification, OnAMeshNoFinerThanTheTextureNeedsIsTheClassificationOfTheInput) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  const ScanClassification x = classify_scan(scene.mesh, scene.spots);
  EXPECT_FALSE(x.proxy.mesh);
  const ReliefClassification direct =
      classify_relief(scene.mesh, resolve_spots(scene.mesh, scene.spots));
  EXPECT_EQ(x.classification.labels, direct.labels);
  EXPECT_TRUE(x.classification.decision_values.isApprox(direct.decision_values));
}

// A proxy of 6 edges a period (the 60k bird has 9): every input vertex takes the values at its
// closest point on the proxy, so its label is, but where labels change within a proxy face,
// that of the proxy's own classification at the proxy vertex nearest to it; the outliers are
// input vertices inside the spots.
TEST(ProxyClassification, OnAProxyEveryInputVertexTakesTheProxysValues) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 60000});
  const ScanClassification x = classify_scan(scene.mesh, scene.spots, {}, {.edges_per_period = 6});
  ASSERT_TRUE(x.proxy.mesh) << x.proxy.reason;
  const SurfaceMesh& proxy = *x.proxy.mesh;
  EXPECT_LT(proxy.n_vertices(), scene.mesh.n_vertices() / 2);
  const ReliefClassification& r = x.classification;
  ASSERT_EQ(r.labels.size(), scene.mesh.n_vertices());
  ASSERT_EQ(std::size_t(r.decision_values.size()), scene.mesh.n_vertices());
  EXPECT_GT(test::scene_kappa(scene, r.labels), 0.7);
  const ReliefClassification own = classify_relief(proxy, resolve_spots(proxy, scene.spots));
  const ClosestPointQuery on_proxy(proxy);
  std::size_t same = 0;
  for (Vertex v : scene.mesh.vertices()) {
    const ClosestPoint q = on_proxy.closest(scene.mesh.position(v));
    const std::array<Vertex, 3> c = proxy.face_vertices(q.point.face);
    const Vertex nearest = *std::min_element(c.begin(), c.end(), [&](Vertex a, Vertex b) {
      return (proxy.position(a) - q.position).norm() < (proxy.position(b) - q.position).norm();
    });
    same += own.labels[nearest.idx()] == r.labels[v.idx()];
  }
  EXPECT_GT(double(same) / double(scene.mesh.n_vertices()), 0.97);
  // Where the region filter keeps a region, its labels are the decision values' signs.
  std::size_t agree = 0;
  for (std::size_t i = 0; i < r.labels.size(); ++i) {
    agree += (r.decision_values[Eigen::Index(i)] > 0) == (r.labels[i] != 0);
  }
  EXPECT_GT(double(agree) / double(r.labels.size()), 0.95);
  const double slack = 2 * x.proxy.edge;
  for (Vertex v : r.outliers) {
    ASSERT_LT(v.idx(), scene.mesh.n_vertices());
    const Vec3& p = scene.mesh.position(v);
    bool in_a_spot = false;
    for (const auto* spots : {&scene.spots.relief, &scene.spots.background}) {
      for (const Spot& s : *spots) in_a_spot |= (p - s.center).norm() < s.radius + slack;
    }
    EXPECT_TRUE(in_a_spot) << "outlier " << v.idx();
  }
}

}  // namespace
}  // namespace reliefseg
