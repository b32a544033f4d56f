#include "reliefseg/parts/partition.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/eval/part_scores.h"
#include "test_support.h"

namespace reliefseg {
namespace {

namespace fs = std::filesystem;

/// Princeton benchmark model 241 (a bird, 6952 faces) and its 12 human segmentations.
class PsbBird : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path dir = test::data_dir() / "psb-dev";
    mesh_ = new SurfaceMesh(read_mesh(dir / "off" / "241.off").mesh);
    truths_ = new std::vector<std::vector<int>>;
    for (const auto& entry : fs::directory_iterator(dir / "seg" / "241")) {
      truths_->push_back(read_labels(entry.path()));
    }
  }
  static void TearDownTestSuite() {
    delete mesh_;
    delete truths_;
  }
  static PartScores score(const std::vector<int>& labels) {
    std::vector<PartScores> scores;
    for (const auto& t : *truths_) scores.push_back(compare_segmentations(*mesh_, labels, t));
    return average(scores);
  }
  static SurfaceMesh* mesh_;
  static std::vector<std::vector<int>>* truths_;
};
SurfaceMesh* PsbBird::mesh_ = nullptr;
std::vector<std::vector<int>>* PsbBird::truths_ = nullptr;

TEST_F(PsbBird, FivePartsAgreeWithThePeopleWhoSegmentedIt) {
  PartitionOptions options;
  options.k = 5;  // the most common human count
  const PartitionResult r = partition(*mesh_, options);
  ASSERT_EQ(r.labels.size(), mesh_->n_faces());
  EXPECT_EQ(std::set<int>(r.labels.begin(), r.labels.end()), (std::set<int>{0, 1, 2, 3, 4}));
  const PartScores s = score(r.labels);
  // Measured 0.19 and 0.26; single models vary with the seed (0.15-0.20 over seeds 1-5), the
  // benchmark's average is checked in the slow tests.
  EXPECT_LT(s.rand_index, 0.25);
  EXPECT_LT(s.hamming, 0.35);
  // The tree: the root and its five leaves, clustered on the coarsest level.
  ASSERT_EQ(r.regions.size(), 6u);
  EXPECT_EQ(r.regions[0].segmented_on, 0);
  EXPECT_EQ(r.regions[0].fs_faces, r.fs_level_faces[0]);
  std::size_t faces = 0;
  for (int c : r.regions[0].children) {
    EXPECT_EQ(r.regions[c].parent, 0);
    EXPECT_GT(r.regions[c].input_faces, 0u);
    faces += r.regions[c].input_faces;
  }
  EXPECT_EQ(faces, mesh_->n_faces());
  EXPECT_GT(r.smoothing.segments, 0u);
  // Same seed, same result; the timings add up.
  EXPECT_EQ(partition(*mesh_, options).labels, r.labels);
  EXPECT_LE(r.seconds.remeshing + r.seconds.distances + r.seconds.clustering + r.seconds.mapping +
                r.seconds.smoothing,
            r.seconds.total);
}

TEST_F(PsbBird, SecondLevelSplitsEveryPartOnTheFinerMeshWhereItFits) {
  PartitionOptions options;
  options.k = 3;
  options.levels = 2;
  options.coarse_faces = 1000;
  options.max_region_faces = 1500;
  std::vector<std::string> stages;
  options.progress = [&stages](std::string_view s) { stages.emplace_back(s); };
  const PartitionResult r = partition(*mesh_, options);
  ASSERT_GE(stages.size(), 5u);
  EXPECT_EQ(stages.front(), "remeshing");
  EXPECT_EQ(stages[stages.size() - 2], "mapping");
  EXPECT_EQ(stages.back(), "smoothing");
  for (std::size_t i = 1; i < stages.size(); ++i) EXPECT_NE(stages[i], stages[i - 1]);
  ASSERT_EQ(r.fs_level_faces.size(), 2u);
  EXPECT_EQ(r.fs_level_faces[1], 4 * r.fs_level_faces[0]);
  const std::vector<int>& root = r.regions[0].children;
  ASSERT_EQ(root.size(), 3u);
  std::set<int> leaves;
  for (int c : root) {
    const PartRegion& part = r.regions[c];
    EXPECT_EQ(part.depth, 1);
    ASSERT_GE(part.children.size(), 2u) << "every part is split again";
    // Refined on level 1 where it has fewer than 1500 triangles there (4 per level-0 one), else
    // on level 0.
    if (part.segmented_on == 1) {
      EXPECT_LT(part.fs_faces, 1500u);
    } else {
      EXPECT_EQ(part.segmented_on, 0);
      EXPECT_GE(4 * part.fs_faces, 1500u);
    }
    for (int g : part.children) {
      EXPECT_EQ(r.regions[g].parent, c);
      EXPECT_EQ(r.regions[g].depth, 2);
      EXPECT_TRUE(r.regions[g].children.empty());
      leaves.insert(r.regions[g].label);
    }
  }
  EXPECT_EQ(std::set<int>(r.labels.begin(), r.labels.end()), leaves);
  EXPECT_EQ(*leaves.rbegin(), int(leaves.size()) - 1) << "leaf labels are 0 .. #leaves - 1";
}

TEST_F(PsbBird, RefusesBadOptions) {
  PartitionOptions options;
  options.levels = 0;
  EXPECT_THROW(partition(*mesh_, options), InvalidInput);
  options = {};
  options.coarse_faces = 200;
  options.k = 300;
  EXPECT_THROW(partition(*mesh_, options), InvalidInput);
  options = {};
  options.max_region_faces = 0;
  EXPECT_THROW(partition(*mesh_, options), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
