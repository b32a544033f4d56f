#include <gtest/gtest.h>

#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/core/surface_point.h"
#include "reliefseg/scan/proxy_extraction.h"
#include "reliefseg/synth/relief_scene.h"
#include "test_support.h"

namespace reliefseg {
namespace {

double kappa_of(const ReliefScene& scene, const ReliefExtraction& x) {
  if (x.failure) ADD_FAILURE() << x.failure->message;
  return x.failure
             ? 0
             : score_labels(std::vector<int>(scene.labels.begin(), scene.labels.end()), x.labels)
                   .kappa;
}

// The same scene at 60k vertices (9 edges a texture period, as the defaults were chosen) and
// at 300k (20 edges a period, where r = 8 edges is 0.4 periods): the finer scan runs on a
// proxy of 12 edges a period and its relief, cut out of the 300k vertices, is as accurate,
// with the faces either way round.
TEST(ProxyExtraction, AFinerScanOfTheSceneGivesTheSameRelief) {
  const SceneSpec& spec = find_scene("bird-dimples");
  const ReliefScene coarse = make_scene(spec, {.vertices = 60000});
  const ExtractionOptions classify{.method = ExtractionMethod::Classify};
  const ScanExtraction at_60k =
      extract_relief_from_scan(coarse.mesh, coarse.spots, coarse.contours, classify);
  EXPECT_FALSE(at_60k.proxy.mesh);
  const double kappa = kappa_of(coarse, at_60k.relief);
  EXPECT_GT(kappa, 0.97);
  ReliefScene fine = make_scene(spec, {.vertices = 300000});
  for (const bool reversed : {false, true}) {
    if (reversed) fine.mesh = reverse_orientation(fine.mesh);
    const ScanExtraction x =
        extract_relief_from_scan(fine.mesh, fine.spots, fine.contours, classify);
    ASSERT_TRUE(x.proxy.mesh) << x.proxy.reason;
    EXPECT_LT(x.proxy.mesh->n_vertices(), fine.mesh.n_vertices() / 2);
    EXPECT_EQ(x.relief.against_normals, reversed);
    EXPECT_NEAR(kappa_of(fine, x.relief), kappa, 0.02) << "reversed " << reversed;
    for (const Contour& c : x.relief.boundary.final) {  // carried onto the input
      for (const ClosestPoint& s : c.curve.snaxels) {
        EXPECT_LT((position(fine.mesh, s.point) - s.position).norm(), 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace reliefseg
