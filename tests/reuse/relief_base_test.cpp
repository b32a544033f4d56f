#include "reliefseg/reuse/relief_base.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/relief/cut_mesh.h"
#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/synth/random_scene.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {
namespace {

struct Errors {
  double base_rms = 0, base_max = 0, height_rms = 0;  ///< in units of h
};

/// The fit's errors at the relief's vertices against the scene's truth: the fitted base's
/// offset from the true one along the true normal, and the heights' error.
Errors errors_against_truth(const SceneSpec& spec, const SceneOptions& options,
                            const ReliefScene& scene, const ReliefBase& base) {
  const SceneBaseTruth truth = scene_base_truth(spec, options, scene);
  Errors e;
  std::size_t count = 0;
  for (Vertex v : scene.mesh.vertices()) {
    if (scene.labels[v.idx()] != 1) continue;
    const double off = (base.base[v] - truth.base[v.idx()]).dot(truth.normal[v.idx()]);
    e.base_rms += off * off;
    e.base_max = std::max(e.base_max, std::abs(off));
    e.height_rms += std::pow(base.height[v] - truth.height[v.idx()], 2);
    ++count;
  }
  const double h = scene.relief_height;
  e.base_rms = std::sqrt(e.base_rms / double(count)) / h;
  e.base_max /= h;
  e.height_rms = std::sqrt(e.height_rms / double(count)) / h;
  return e;
}

TEST(ReliefBase, FollowsTheTrueBaseOnTheCatalogueScenes) {
  // The true labels and period, 20k vertices. Measured 2026-12-25: base RMS 0.36-2.5% of h,
  // largest error 1.7-9.3%, heights as the base; lady-weak-step 11% (its pits, 1 mm deep, are
  // deeper than its 0.8 mm step: their mean level under the relief is uncertain by more).
  for (const SceneSpec& spec : scene_catalogue()) {
    const SceneOptions options{.vertices = 20000};
    const ReliefScene scene = make_scene(spec, options);
    const ReliefBase base =
        estimate_relief_base(scene.mesh, scene.labels, {.texture_period = spec.texture_period});
    EXPECT_FALSE(base.period_measured);
    EXPECT_NEAR(base.cutoff, 4 * spec.texture_period, 1e-12);
    const Errors e = errors_against_truth(spec, options, scene, base);
    const double rms = spec.name == "lady-weak-step" ? 0.15 : 0.03;
    EXPECT_LT(e.base_rms, rms) << spec.name;
    EXPECT_LT(e.height_rms, rms) << spec.name;
    EXPECT_LT(e.base_max, spec.name == "lady-weak-step" ? 0.5 : 0.1) << spec.name;
    // The texture the fit removed: the background's heights over the base.
    EXPECT_GT(base.background_rms, 0.1 * spec.texture_depth) << spec.name;
    EXPECT_LT(base.background_rms, spec.texture_depth) << spec.name;
  }
}

TEST(ReliefBase, MeasuresARegularTexturesPeriodOnTheBackground) {
  // figure-pits' stochastic pits are left out: their structure function levels off at 14 mm.
  for (const std::string name :
       {"bird-dimples", "men-two-textures", "letters-knurl", "band-grooves", "vase-bird"}) {
    const SceneSpec& spec = find_scene(name);
    const SceneOptions options{.vertices = 20000};
    const ReliefScene scene = make_scene(spec, options);
    const ReliefBase base = estimate_relief_base(scene.mesh, scene.labels);
    EXPECT_TRUE(base.period_measured);
    EXPECT_NEAR(base.texture_period, spec.texture_period, 0.25 * spec.texture_period) << name;
    EXPECT_LT(errors_against_truth(spec, options, scene, base).base_rms, 0.03) << name;
    EXPECT_TRUE(base.problems.empty()) << name << ": " << base.problems.front();
  }
  // At 8k vertices (3.6 edges a period) the dimples read 10.7 mm: the reading says it is
  // uncertain. A given period is not questioned.
  const SceneSpec& bird = find_scene("bird-dimples");
  const ReliefScene coarse = make_scene(bird, {.vertices = 8000});
  const ReliefBase guessed = estimate_relief_base(coarse.mesh, coarse.labels);
  EXPECT_GT(guessed.texture_period, 2 * bird.texture_period);
  ASSERT_EQ(guessed.problems.size(), 1u);
  EXPECT_NE(guessed.problems[0].find("uncertain"), std::string::npos);
  EXPECT_TRUE(
      estimate_relief_base(coarse.mesh, coarse.labels, {.texture_period = 4}).problems.empty());
}

TEST(ReliefBase, HoldsWithExtractsOwnLabels) {
  // extract's labels (its default method, the scenes' spots and contours; 20k vertices) and the
  // measured period, errors at the true relief's vertices. Measured 2026-12-24: base RMS 0.52%
  // and 0.93% of h, heights the same (men 2.0%, band 0.35%, figure-pits 2.4%; extract gives no
  // result on lady-weak-step and vase-bird at 20k).
  for (const std::string name : {"bird-dimples", "letters-knurl"}) {
    const SceneSpec& spec = find_scene(name);
    const SceneOptions options{.vertices = 20000};
    const ReliefScene scene = make_scene(spec, options);
    const ReliefExtraction x =
        extract_relief(scene.mesh, resolve_spots(scene.mesh, scene.spots), scene.contours);
    ASSERT_FALSE(x.failure) << name;
    const std::vector<std::uint8_t> labels(x.labels.begin(), x.labels.end());
    const Errors e =
        errors_against_truth(spec, options, scene, estimate_relief_base(scene.mesh, labels));
    EXPECT_LT(e.base_rms, 0.02) << name;
    EXPECT_LT(e.base_max, 0.08) << name;
    EXPECT_LT(e.height_rms, 0.03) << name;
  }
}

TEST(ReliefBase, TheFitFollowsTheReliefsAreaNotTheScansResolution) {
  // The same scene at 20k and 60k vertices: the fit mesh (edge cutoff / 8) has the same size,
  // a small share of the scan's, and the base is as close to the truth at both.
  const SceneSpec& spec = find_scene("bird-dimples");
  std::vector<std::size_t> fit_vertices;
  for (const std::size_t vertices : {20000u, 60000u}) {
    const SceneOptions options{.vertices = vertices};
    const ReliefScene scene = make_scene(spec, options);
    const ReliefBase base =
        estimate_relief_base(scene.mesh, scene.labels, {.texture_period = spec.texture_period});
    EXPECT_LT(base.fit_vertices, scene.mesh.n_vertices() / 5) << vertices;
    fit_vertices.push_back(base.fit_vertices);
    const Errors e = errors_against_truth(spec, options, scene, base);
    EXPECT_LT(e.base_rms, 0.015) << vertices;  // measured 0.84% and 0.58%
    EXPECT_LT(e.height_rms, 0.015) << vertices;
  }
  EXPECT_NEAR(double(fit_vertices[1]) / double(fit_vertices[0]), 1, 0.1);
}

TEST(ReliefBase, HoldsTheEdgeOfTheSolvedRegion) {
  // Random training seed 24 at 20k vertices (three reliefs, 2 mm grooves): fit-mesh vertices at
  // the edge of the solved region, held by data alone, flew off by up to 137 mm and the
  // closest points of relief vertices found the slivers they drew (base max error 153% of h).
  // Held in place: RMS 7.8%, max 20% (the old fit on the scan itself: 5.4%, 18%).
  const RandomScene r = make_random_scene({.seed = 24, .vertices = 20000});
  const ReliefBase base =
      estimate_relief_base(r.scene.mesh, r.scene.labels, {.texture_period = r.spec.texture_period});
  const Errors e = errors_against_truth(r.spec, r.options, r.scene, base);
  EXPECT_LT(e.base_rms, 0.1);
  EXPECT_LT(e.base_max, 0.3);
  EXPECT_LT(e.height_rms, 0.1);
}

TEST(ReliefBase, TheBaseUnderAReliefMeshFollowsItVertexForVertex) {
  // The relief's faces: each vertex on a mesh vertex, whose base and height it takes exactly.
  // A relief cut along a curve (the mesh cut where x = 50): vertices inside faces, whose base
  // lies between their corners'.
  const SceneSpec& spec = find_scene("bird-dimples");
  const ReliefScene scene = make_scene(spec, {.vertices = 8000});
  const ReliefBase base = estimate_relief_base(scene.mesh, scene.labels, {.texture_period = 4});
  const ClosestPointQuery query(scene.mesh);
  const BuiltMesh relief = relief_faces(scene.mesh, scene.labels);
  ASSERT_GT(relief.mesh.n_faces(), 100u);
  const BaseUnder under = base_under(relief.mesh, query, base);
  ASSERT_EQ(under.base.n_faces(), relief.mesh.n_faces());
  for (Face f : relief.mesh.faces()) {
    ASSERT_EQ(under.base.face_vertices(f), relief.mesh.face_vertices(f));
  }
  for (Vertex v : relief.mesh.vertices()) {
    const Vertex m(relief.input_vertex[v.idx()]);
    ASSERT_EQ(scene.labels[m.idx()], 1);
    ASSERT_EQ(relief.mesh.position(v), scene.mesh.position(m));
    ASSERT_LT((under.base.position(v) - base.base[m]).norm(), 1e-9);
    ASSERT_NEAR(under.height[v.idx()], base.height[m], 1e-9);
  }
  VertexData<double> x(scene.mesh);
  for (Vertex v : scene.mesh.vertices()) x[v] = scene.mesh.position(v).x() - 50;
  const SurfaceMesh& half = cut_along_zero_set(scene.mesh, x).relief.mesh;
  const BaseUnder cut = base_under(half, query, base);
  for (Vertex v : half.vertices()) {
    const SurfacePoint p = query.closest(half.position(v)).point;
    ASSERT_LT((cut.base.position(v) - interpolate(scene.mesh, base.base, p)).norm(), 1e-9);
  }
}

TEST(ReliefBase, RefusesInputItCannotFit) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 4000});
  std::vector<std::uint8_t> labels = scene.labels;
  labels.pop_back();
  EXPECT_THROW(estimate_relief_base(scene.mesh, labels, {.texture_period = 4}), InvalidInput);
  labels.assign(scene.mesh.n_vertices(), 0);  // no relief
  EXPECT_THROW(estimate_relief_base(scene.mesh, labels, {.texture_period = 4}), InvalidInput);
  EXPECT_THROW(relief_faces(scene.mesh, labels), InvalidInput);
  // A margin beyond the reach leaves the fit no data: its system would be singular.
  EXPECT_THROW(
      estimate_relief_base(scene.mesh, scene.labels, {.texture_period = 4, .margin_periods = 10}),
      InvalidInput);
  labels.assign(scene.mesh.n_vertices(), 1);  // no background
  EXPECT_THROW(estimate_relief_base(scene.mesh, labels, {.texture_period = 4}), InvalidInput);
  for (const ReliefBaseOptions& bad :
       {ReliefBaseOptions{.texture_period = -1}, ReliefBaseOptions{.cutoff_periods = 0},
        ReliefBaseOptions{.margin_periods = std::nan("")}, ReliefBaseOptions{.reach_cutoffs = 0},
        ReliefBaseOptions{.fit_edges_per_cutoff = 0}}) {
    EXPECT_THROW(estimate_relief_base(scene.mesh, scene.labels, bad), InvalidInput);
  }
}

}  // namespace
}  // namespace reliefseg
