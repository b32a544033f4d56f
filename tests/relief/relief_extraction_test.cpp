#include "reliefseg/relief/relief_extraction.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "reliefseg/synth/primitives.h"
#include "reliefseg/synth/relief_scene.h"
#include "test_support.h"

namespace reliefseg {
namespace {

/// The two figures of men-two-textures, the contour round the left one (x < 50) first.
const ReliefScene& two_figures() {
  static const ReliefScene scene = [] {
    ReliefScene s = make_scene(find_scene("men-two-textures"), {.vertices = 40000});
    EXPECT_EQ(s.contours.size(), 2u);
    std::sort(s.contours.begin(), s.contours.end(),
              [](const Curve& a, const Curve& b) { return a.points[0].x() < b.points[0].x(); });
    return s;
  }();
  return scene;
}

/// Spots on the left figure only.
TrainingSpots left_spots(const ReliefScene& scene) {
  TrainingSpots spots = scene.spots;
  std::erase_if(spots.relief, [](const Spot& s) { return s.center.x() > 50; });
  EXPECT_FALSE(spots.relief.empty());
  return spots;
}

TEST(ReliefExtraction, AContourMarksAReliefWithoutASpot) {
  const ReliefScene scene = two_figures();
  const ReliefExtraction x =
      extract_relief(scene.mesh, resolve_spots(scene.mesh, left_spots(scene)), scene.contours,
                     {.method = ExtractionMethod::Classify});
  ASSERT_FALSE(x.failure) << x.failure->message;
  EXPECT_EQ(x.relief_components, 2u);
  // The right figure, with no spot of its own, is found (the spots alone drop it).
  std::size_t right = 0, found = 0;
  for (Vertex v : scene.mesh.vertices()) {
    if (!scene.labels[v.idx()] || scene.mesh.position(v).x() < 50) continue;
    ++right;
    found += x.labels[v.idx()];
  }
  EXPECT_GT(double(found), 0.85 * double(right));
}

TEST(ReliefExtraction, AContourRoundNoReliefIsAFailure) {
  ReliefScene scene = two_figures();
  // The right contour replaced by a square on the background between the figures: its snake
  // collapses (fewer parts than contours) or stays on no step.
  scene.contours[1] = {.closed = true,
                       .points = {{46, 20, 0}, {54, 20, 0}, {54, 28, 0}, {46, 28, 0}}};
  const ReliefExtraction x =
      extract_relief(scene.mesh, resolve_spots(scene.mesh, left_spots(scene)), scene.contours,
                     {.method = ExtractionMethod::Classify});
  ASSERT_TRUE(x.failure);
  EXPECT_TRUE(x.failure->reason == FailureReason::MissingParts ||
              x.failure->reason == FailureReason::StepMissing)
      << x.failure->message;
  EXPECT_TRUE(x.labels.empty());
}

TEST(ReliefExtraction, AContourAcrossAReliefIsAFailureNotBadInput) {
  // The left figure's contour alone, moved right until its left side runs across the
  // figure's middle: the classification labels relief along it, as a false relief patch on
  // the background would, so the result is refused (exit 4), not the input (exit 3).
  ReliefScene scene = two_figures();
  double figure_low = 1e300, figure_high = -1e300, contour_low = 1e300;
  for (Vertex v : scene.mesh.vertices()) {
    const double x = scene.mesh.position(v).x();
    if (!scene.labels[v.idx()] || x > 50) continue;
    figure_low = std::min(figure_low, x);
    figure_high = std::max(figure_high, x);
  }
  std::vector<Curve> contour{scene.contours[0]};
  for (const Vec3& p : contour[0].points) contour_low = std::min(contour_low, p.x());
  for (Vec3& p : contour[0].points) p.x() += 0.5 * (figure_low + figure_high) - contour_low;
  const ReliefExtraction x =
      extract_relief(scene.mesh, resolve_spots(scene.mesh, left_spots(scene)), contour,
                     {.method = ExtractionMethod::Classify});
  ASSERT_TRUE(x.failure);
  EXPECT_EQ(x.failure->reason, FailureReason::ContourOnRelief) << x.failure->message;
  EXPECT_NE(x.failure->message.find("contour 0 runs over"), std::string::npos);
  EXPECT_TRUE(x.labels.empty());
}

TEST(ReliefExtraction, AReliefMarkedBySpotsButLeftOutIsAFailure) {
  ReliefScene scene = two_figures();
  scene.contours.pop_back();  // spots on both figures, a contour round the left one only
  const ReliefExtraction x = extract_relief(scene.mesh, resolve_spots(scene.mesh, scene.spots),
                                            scene.contours, {.method = ExtractionMethod::Classify});
  ASSERT_TRUE(x.failure);
  EXPECT_EQ(x.failure->reason, FailureReason::ReliefLeftOut) << x.failure->message;
}

TEST(ReliefExtraction, ResultsThatContradictTheSpotsAreFailures) {
  // One of band-grooves' two open contours: the region on its relief side holds the band and
  // the background beyond its far edge (kappa 0.33 with exit 0); two of the four background
  // spots lie there.
  ReliefScene scene = make_scene(find_scene("band-grooves"), {.vertices = 20000});
  ASSERT_EQ(scene.contours.size(), 2u);
  const SpotVertices spots = resolve_spots(scene.mesh, scene.spots);
  for (std::size_t kept = 0; kept < 2; ++kept) {
    const std::vector<Curve> one{scene.contours[kept]};
    for (const ExtractionMethod method :
         {ExtractionMethod::Smooth, ExtractionMethod::Auto, ExtractionMethod::Classify}) {
      const ReliefExtraction x = extract_relief(scene.mesh, spots, one, {.method = method});
      ASSERT_TRUE(x.failure) << "contour " << kept << ", method " << int(method);
      EXPECT_TRUE(x.failure->reason == FailureReason::SpotsContradict ||
                  x.failure->reason == FailureReason::ReliefLeftOut)
          << x.failure->message;
      EXPECT_TRUE(x.labels.empty());
    }
  }
  // Both contours: no contradiction.
  const ReliefExtraction both =
      extract_relief(scene.mesh, spots, scene.contours, {.method = ExtractionMethod::Smooth});
  EXPECT_FALSE(both.failure) << both.failure->message;
}

TEST(ReliefExtraction, ADistantPartOfTheScanDoesNotChangeTheResult) {
  // The default r, the snake's unit (the mean edge length) and the smoothed step field's scale
  // came from the whole mesh: a coarse plate 150 mm away changed all three.
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 12000});
  const SurfaceMesh plate = make_plane({.nx = 10, .ny = 10, .width = 100, .height = 100});
  const SurfaceMesh two = test::with_distant_part(scene.mesh, plate, Vec3(150, 0, 0));
  const std::size_t n = scene.mesh.n_vertices();
  for (const ExtractionMethod method :
       {ExtractionMethod::Classify, ExtractionMethod::Smooth, ExtractionMethod::Auto}) {
    const ReliefExtraction alone = extract_relief(
        scene.mesh, resolve_spots(scene.mesh, scene.spots), scene.contours, {.method = method});
    const ReliefExtraction together =
        extract_relief(two, resolve_spots(two, scene.spots), scene.contours, {.method = method});
    // At 12k vertices classification fails its own checks (a step missing along 11% of the
    // contours, 8% with the plate): the same failure. The classification is the same; the
    // snake ends apart because the closest-point tree gives a point nearest a vertex (as near
    // every face round it) to the first such face it visits, and the plate's faces change the
    // tree. A rule that does not depend on the tree (the lowest-numbered face, or the face
    // facing the point) moves the remesher's projections too, and the texture-band partition's
    // slow test then fails (band purity 0.76-0.89 against its 0.9).
    ASSERT_EQ(bool(together.failure), bool(alone.failure)) << "method " << int(method);
    EXPECT_EQ(bool(alone.failure), method == ExtractionMethod::Classify);
    EXPECT_EQ(together.method, alone.method);
    if (alone.failure) {
      EXPECT_EQ(together.failure->reason, alone.failure->reason);
      continue;
    }
    ASSERT_EQ(together.labels.size(), n + plate.n_vertices());
    EXPECT_TRUE(std::equal(alone.labels.begin(), alone.labels.end(), together.labels.begin()))
        << "method " << int(method);
    EXPECT_TRUE(std::all_of(together.labels.begin() + std::ptrdiff_t(n), together.labels.end(),
                            [](int label) { return label == 0; }));
  }
}

// cut_relief_out on the mesh an extraction ran on gives what the extraction gave, also when
// it found the relief on the input's reversed surface (against_normals).
TEST(ReliefExtraction, CutReliefOutRepeatsTheExtractionsCut) {
  const ReliefScene scene = make_scene(find_scene("bird-dimples"), {.vertices = 20000});
  const ReliefExtraction x =
      extract_relief(scene.mesh, resolve_spots(scene.mesh, scene.spots), scene.contours);
  ASSERT_FALSE(x.failure) << x.failure->message;
  ReliefExtraction again = x;
  cut_relief_out(scene.mesh, again);
  EXPECT_FALSE(again.failure);
  EXPECT_EQ(again.labels, x.labels);
  EXPECT_EQ(again.cut.relief.mesh.n_faces(), x.cut.relief.mesh.n_faces());
  EXPECT_EQ(again.relief_components, x.relief_components);

  const SurfaceMesh reversed = reverse_orientation(scene.mesh);
  const ReliefExtraction other =
      extract_relief(reversed, resolve_spots(reversed, scene.spots), scene.contours);
  ASSERT_FALSE(other.failure) << other.failure->message;
  ASSERT_TRUE(other.against_normals);
  ReliefExtraction carried = other;
  carried.labels.clear();
  cut_relief_out(reversed, carried);
  EXPECT_FALSE(carried.failure);
  EXPECT_EQ(carried.labels, other.labels);
  EXPECT_EQ(carried.cut.relief.mesh.n_faces(), other.cut.relief.mesh.n_faces());
}

}  // namespace
}  // namespace reliefseg
