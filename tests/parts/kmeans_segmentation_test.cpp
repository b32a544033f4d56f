#include "reliefseg/parts/kmeans_segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>

#include "reliefseg/core/errors.h"

namespace reliefseg {
namespace {

/// A chain of faces 0 - 1 - ... - n-1 with unit steps, 100 across the given cuts (a cut at i
/// separates faces i-1 and i).
FaceGraph chain(std::size_t n, const std::vector<std::size_t>& cuts = {}) {
  FaceGraph g;
  g.neighbours.assign(3 * n, kInvalidIndex);
  g.lengths.assign(3 * n, 0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double l = std::find(cuts.begin(), cuts.end(), i + 1) != cuts.end() ? 100 : 1;
    g.neighbours[3 * i] = Index(i + 1), g.lengths[3 * i] = l;
    g.neighbours[3 * (i + 1) + 1] = Index(i), g.lengths[3 * (i + 1) + 1] = l;
  }
  return g;
}

std::vector<Index> all_faces(const FaceGraph& g) {
  std::vector<Index> faces(g.n_faces());
  std::iota(faces.begin(), faces.end(), Index(0));
  return faces;
}

/// The region labels, run-length: the chain's segments.
std::vector<std::size_t> segment_starts(const std::vector<int>& labels) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 1; i < labels.size(); ++i) {
    if (labels[i] != labels[i - 1]) starts.push_back(i);
  }
  return starts;
}

TEST(KMeansSegmentation, CutsAtTheExpensiveStepWhateverTheFirstSeed) {
  const FaceGraph g = chain(40, {23});
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const KMeansResult r = kmeans_segmentation(g, all_faces(g), {.k = 2, .seed = seed});
    EXPECT_EQ(segment_starts(r.labels), (std::vector<std::size_t>{0, 23})) << "seed " << seed;
    EXPECT_TRUE(r.converged);
  }
}

TEST(KMeansSegmentation, RepresentativeIsTheRegionsMedoid) {
  const FaceGraph g = chain(21);
  const KMeansResult r = kmeans_segmentation(g, all_faces(g), {.k = 1, .probes = 64});
  ASSERT_EQ(r.representatives.size(), 1u);
  EXPECT_EQ(r.representatives[0], 10u);
  EXPECT_DOUBLE_EQ(r.objective, 2 * (1 + 2 + 3 + 4 + 5 + 6 + 7 + 8 + 9 + 10));
}

TEST(KMeansSegmentation, AutomaticKFindsTheSegmentsBetweenCuts) {
  const FaceGraph g = chain(60, {12, 30, 41});
  const KMeansResult r = kmeans_segmentation(g, all_faces(g), {.seed = 3});
  EXPECT_EQ(r.representatives.size(), 4u);
  EXPECT_EQ(segment_starts(r.labels), (std::vector<std::size_t>{0, 12, 30, 41}));
  ASSERT_GE(r.seed_distances.size(), 5u);
  EXPECT_TRUE(std::isinf(r.seed_distances[0]));
  EXPECT_GT(r.seed_distances[3], 100);  // the fourth seed still crosses a cut
  EXPECT_LT(r.seed_distances[4], 20);   // the fifth does not
}

TEST(KMeansSegmentation, AutomaticKTakesTheLastOfTheDropsNearTheLargest) {
  const double inf = std::numeric_limits<double>::infinity();
  // Ratios 0.5, 0.9, 0.22, 0.9: the largest drop, after 4 seeds.
  EXPECT_EQ(automatic_k(std::vector<double>{inf, 100, 50, 45, 10, 9}, 10), 4u);
  // 0.2 after 2 seeds, 0.226 after 4, within 15%: four parts stand apart about as clearly.
  EXPECT_EQ(automatic_k(std::vector<double>{inf, 100, 20, 19, 4.3, 4.25}, 10), 4u);
  // 0.2, then 0.32: the later drop is too weak.
  EXPECT_EQ(automatic_k(std::vector<double>{inf, 100, 20, 19, 6, 5.9}, 10), 2u);
  EXPECT_EQ(automatic_k(std::vector<double>{inf, 100, 20, 19, 4.3, 4.25}, 3), 2u);  // max_k
}

TEST(KMeansSegmentation, UserSeedsNameTheRegions) {
  const FaceGraph g = chain(30, {10, 20});
  const KMeansResult r = kmeans_segmentation(g, all_faces(g), {.seeds = {25, 2, 14}});
  ASSERT_EQ(r.representatives.size(), 3u);
  EXPECT_EQ(r.labels[25], 0);
  EXPECT_EQ(r.labels[2], 1);
  EXPECT_EQ(r.labels[14], 2);
  EXPECT_EQ(segment_starts(r.labels), (std::vector<std::size_t>{0, 10, 20}));
  EXPECT_TRUE(r.seed_distances.empty());
}

TEST(KMeansSegmentation, DistancesRunThroughTheTargetOnly) {
  // Faces 0-9 and 20-29 of a uniform chain: two components of the target.
  const FaceGraph g = chain(30);
  std::vector<Index> target;
  for (Index i = 0; i < 10; ++i) target.push_back(i), target.push_back(20 + i);
  const KMeansResult r = kmeans_segmentation(g, target, {.k = 2, .seed = 5});
  ASSERT_EQ(r.labels.size(), target.size());
  std::set<int> low, high;
  for (std::size_t i = 0; i < target.size(); ++i) (target[i] < 10 ? low : high).insert(r.labels[i]);
  EXPECT_EQ(low.size(), 1u);
  EXPECT_EQ(high.size(), 1u);
  EXPECT_NE(*low.begin(), *high.begin());
  for (const Index rep : r.representatives)
    EXPECT_TRUE(rep == 4 || rep == 5 || rep == 24 || rep == 25);
}

TEST(KMeansSegmentation, DeterministicForASeed) {
  const FaceGraph g = chain(200, {37, 90, 151});
  const KMeansOptions options{.k = 5, .seed = 11, .probes = 8};
  EXPECT_EQ(kmeans_segmentation(g, all_faces(g), options).labels,
            kmeans_segmentation(g, all_faces(g), options).labels);
}

TEST(KMeansSegmentation, RefusesBadInput) {
  const FaceGraph g = chain(10);
  const std::vector<Index> all = all_faces(g);
  EXPECT_THROW(kmeans_segmentation(g, {}, {.k = 1}), InvalidInput);
  EXPECT_THROW(kmeans_segmentation(g, all, {.k = 11}), InvalidInput);
  EXPECT_THROW(kmeans_segmentation(g, std::vector<Index>{1, 1}, {.k = 1}), InvalidInput);
  EXPECT_THROW(kmeans_segmentation(g, std::vector<Index>{1, 10}, {.k = 1}), InvalidInput);
  EXPECT_THROW(kmeans_segmentation(g, all, {.seeds = {3, 3}}), InvalidInput);
  EXPECT_THROW(kmeans_segmentation(g, std::vector<Index>{1, 2}, {.seeds = {3}}), InvalidInput);
  EXPECT_THROW(kmeans_segmentation(g, all, {.max_k = 1}), InvalidInput);
  EXPECT_THROW(kmeans_segmentation(g, all, {.k = 2, .max_iterations = 0}), InvalidInput);
  EXPECT_THROW(kmeans_segmentation(g, all, {.k = 2, .probes = 0}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
