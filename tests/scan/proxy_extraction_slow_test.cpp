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
// proxy of 12 edges a period and its relief, cut out of the 300k vertices, is as accurate by
// either approach, with the faces either way round. (The smoothing approach's r there is 8/9
// of the period: with 8 of the proxy's edges its snake did not settle. With the faces
// reversed it still does not settle on that proxy: a failure, not yet a relief.)
TEST(ProxyExtraction, AFinerScanOfTheSceneGivesTheSameRelief) {
  const SceneSpec& spec = find_scene("bird-dimples");
  const ReliefScene coarse = make_scene(spec, {.vertices = 60000});
  const ReliefScene fine = make_scene(spec, {.vertices = 300000});
  const SurfaceMesh fine_reversed = reverse_orientation(fine.mesh);
  for (const ExtractionMethod method : {ExtractionMethod::Classify, ExtractionMethod::Smooth}) {
    SCOPED_TRACE(int(method));
    const ExtractionOptions options{.method = method};
    const ScanExtraction at_60k =
        extract_relief_from_scan(coarse.mesh, coarse.spots, coarse.contours, options);
    EXPECT_FALSE(at_60k.proxy.mesh);
    const double kappa = kappa_of(coarse, at_60k.relief);
    EXPECT_GT(kappa, 0.97);
    for (const bool reversed : {false, true}) {
      const SurfaceMesh& mesh = reversed ? fine_reversed : fine.mesh;
      const ScanExtraction x = extract_relief_from_scan(mesh, fine.spots, fine.contours, options);
      ASSERT_TRUE(x.proxy.mesh) << x.proxy.reason;
      EXPECT_LT(x.proxy.mesh->n_vertices(), mesh.n_vertices() / 2);
      // Smoothing with the faces reversed may fail (exit 4), but not give a wrong relief.
      if (reversed && method == ExtractionMethod::Smooth && x.relief.failure) continue;
      EXPECT_EQ(x.relief.against_normals, reversed);
      EXPECT_NEAR(kappa_of(fine, x.relief), kappa, 0.02) << "reversed " << reversed;
      if (x.relief.smoothing) {
        EXPECT_DOUBLE_EQ(x.relief.smoothing->radius, x.proxy.radius);
      }
      for (const Contour& c : x.relief.boundary.final) {  // carried onto the input
        for (const ClosestPoint& s : c.curve.snaxels) {
          EXPECT_LT((position(mesh, s.point) - s.position).norm(), 1e-9);
        }
      }
    }
  }
}

// Without spots, the period read beside the contour makes the same proxy of the 300k scan,
// and smoothing there gives the relief it gives at 60k.
TEST(ProxyExtraction, AFinerScanWithoutSpotsRunsOnAProxyByThePeriodBesideTheContour) {
  const SceneSpec& spec = find_scene("bird-dimples");
  const ExtractionOptions options{.method = ExtractionMethod::Smooth};
  const ReliefScene coarse = make_scene(spec, {.vertices = 60000});
  const ScanExtraction at_60k =
      extract_relief_from_scan(coarse.mesh, std::nullopt, coarse.contours, options);
  EXPECT_FALSE(at_60k.proxy.mesh);
  const ReliefScene fine = make_scene(spec, {.vertices = 300000});
  const ScanExtraction x =
      extract_relief_from_scan(fine.mesh, std::nullopt, fine.contours, options);
  ASSERT_TRUE(x.proxy.mesh) << x.proxy.reason;
  EXPECT_EQ(x.proxy.period_from, "the background beside the contours");
  EXPECT_NEAR(x.proxy.period.period, spec.texture_period, 0.15 * spec.texture_period);
  EXPECT_NEAR(kappa_of(fine, x.relief), kappa_of(coarse, at_60k.relief), 0.02);
}

}  // namespace
}  // namespace reliefseg
