#include "reliefseg/eval/part_scores.h"

#include <gtest/gtest.h>

#include <cmath>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

TEST(PartScores, HandComputedFourFaces) {
  // Faces 0..3; predicted {0,0,1,1}, truth {0,0,0,1}: segment sizes a = (2, 2), b = (3, 1),
  // overlaps n00 = 2, n10 = 1, n11 = 1.
  const SurfaceMesh mesh = make_plane({.nx = 2, .ny = 1});
  ASSERT_EQ(mesh.n_faces(), 4u);
  const PartScores s =
      compare_segmentations(mesh, std::vector<int>{0, 0, 1, 1}, std::vector<int>{0, 0, 0, 1});
  EXPECT_NEAR(s.hamming_rm, 1 - 3.0 / 4, 1e-12);  // best overlaps per truth segment: 2 + 1
  EXPECT_NEAR(s.hamming_rf, 1 - 3.0 / 4, 1e-12);  // per predicted segment: 2 + 1
  EXPECT_NEAR(s.hamming, 0.25, 1e-12);
  // Pairs: 6 in all, 2 together in predicted, 3 in truth, 1 in both: RI = (6 - 2 - 3 + 2) / 6.
  EXPECT_NEAR(s.rand_index, 0.5, 1e-12);
  // E(S1,S2) per face: 0, 0, 1/2, 1/2 (sum 1); E(S2,S1): 1/3, 1/3, 2/3, 0 (sum 4/3).
  EXPECT_NEAR(s.gce, 1.0 / 4, 1e-12);
  EXPECT_NEAR(s.lce, 0.5 / 4, 1e-12);
  EXPECT_GT(s.cut_discrepancy, 0);
}

TEST(PartScores, CutDiscrepancyIsTheGeodesicGapBetweenCuts) {
  // A 4 x 1 strip of unit cells: cutting at x = 1 versus x = 3 puts every cut vertex 2 edges
  // from the other cut, versus x = 2 only 1 (no edge moves more than its length along x), so
  // the discrepancy doubles; it does not change when the mesh is scaled.
  const SurfaceMesh strip = make_plane({.nx = 4, .ny = 1, .width = 4, .height = 1});
  auto cut_at = [&](const SurfaceMesh& mesh, double x, double scale) {
    std::vector<int> s(mesh.n_faces());
    for (Face f : mesh.faces()) {
      double cx = 0;
      for (Vertex v : mesh.face_vertices(f)) cx += mesh.position(v).x() / 3;
      s[f.idx()] = cx < x * scale ? 0 : 1;
    }
    return s;
  };
  const double near =
      compare_segmentations(strip, cut_at(strip, 1, 1), cut_at(strip, 2, 1)).cut_discrepancy;
  const double far =
      compare_segmentations(strip, cut_at(strip, 1, 1), cut_at(strip, 3, 1)).cut_discrepancy;
  EXPECT_NEAR(far / near, 2.0, 1e-12);
  const SurfaceMesh big = make_plane({.nx = 4, .ny = 1, .width = 8, .height = 2});
  EXPECT_NEAR(compare_segmentations(big, cut_at(big, 1, 2), cut_at(big, 3, 2)).cut_discrepancy, far,
              1e-12);
}

TEST(PartScores, IdenticalSegmentationsScoreZeroAndRenumberingDoesNotMatter) {
  const SurfaceMesh mesh = make_plane({.nx = 6, .ny = 6});
  std::vector<int> a(mesh.n_faces()), b(mesh.n_faces());
  for (Face f : mesh.faces()) a[f.idx()] = f.idx() < 36 ? 4 : 9, b[f.idx()] = f.idx() < 36 ? 1 : 0;
  const PartScores s = compare_segmentations(mesh, a, b);
  for (double x : {s.cut_discrepancy, s.hamming, s.rand_index, s.gce, s.lce}) EXPECT_EQ(x, 0);
  // One segment each: no cut, so the cut discrepancy is undefined.
  const std::vector<int> one(mesh.n_faces(), 0);
  EXPECT_TRUE(std::isnan(compare_segmentations(mesh, one, one).cut_discrepancy));
  EXPECT_THROW(compare_segmentations(mesh, std::vector<int>{1, 2}, one), InvalidInput);
}

TEST(PartScores, HumanSegmentationsOfTheBenchmark) {
  // Model 1 (a human figure) and its 16 human segmentations.
  const auto dir = test::data_dir() / "psb-dev";
  const BuiltMesh built = read_mesh(dir / "off" / "1.off");
  const std::vector<int> first = read_labels(dir / "seg" / "1" / "1_0.seg");
  const PartScores self = compare_segmentations(built.mesh, first, first);
  EXPECT_EQ(self.hamming + self.rand_index + self.gce + self.lce + self.cut_discrepancy, 0);
  std::vector<PartScores> others;
  for (int k = 1; k < 16; ++k) {
    const auto path = dir / "seg" / "1" / ("1_" + std::to_string(k) + ".seg");
    others.push_back(compare_segmentations(built.mesh, first, read_labels(path)));
  }
  const PartScores mean = average(others);
  // People disagree, but much less than unrelated segmentations would.
  for (double x : {mean.cut_discrepancy, mean.hamming, mean.rand_index, mean.gce, mean.lce}) {
    EXPECT_GT(x, 0.01);
    EXPECT_LT(x, 0.4);
  }
  EXPECT_LE(mean.lce, mean.gce);  // LCE <= GCE always
}

}  // namespace
}  // namespace reliefseg
