#include "reliefseg/eval/psb_dataset.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include <algorithm>
#include <fstream>

#include "reliefseg/core/errors.h"
#include "test_support.h"

namespace reliefseg {
namespace {

namespace fs = std::filesystem;

TEST(PsbDataset, ReadsTheSharedModelsAndTheirHumanSegmentations) {
  const std::vector<PsbModel> models = read_psb_dataset(test::data_dir() / "psb-dev");
  ASSERT_EQ(models.size(), 19u);
  EXPECT_EQ(models[0].id, "1");
  EXPECT_EQ(models[0].category, "Human");
  EXPECT_EQ(models[0].truths.size(), 16u);  // MANIFEST.csv's n_human_segmentations
  for (const auto& t : models[0].truths) EXPECT_EQ(t.size(), 9408u);
  const auto bird =
      std::find_if(models.begin(), models.end(), [](const PsbModel& m) { return m.id == "241"; });
  ASSERT_NE(bird, models.end());
  EXPECT_EQ(bird->truths.size(), 12u);
  const std::size_t k = bird->most_common_count();
  EXPECT_GE(k, 4u);  // the manifest's range of segment counts
  EXPECT_LE(k, 6u);
}

TEST(PsbDataset, MostCommonCountPrefersTheSmallerOnATie) {
  PsbModel m;
  m.truths = {{0, 1, 1}, {0, 1, 2}, {0, 0, 0}, {2, 1, 0}, {1, 0, 1}};  // counts 2, 3, 1, 3, 2
  EXPECT_EQ(m.most_common_count(), 2u);
}

TEST(PsbDataset, RefusesAMissingOrMalformedFolder) {
  const fs::path dir = fs::temp_directory_path() / ("psb-" + std::to_string(::getpid()));
  fs::create_directories(dir / "off");
  EXPECT_THROW(read_psb_dataset(dir), InvalidInput);  // no manifest
  std::ofstream(dir / "MANIFEST.csv") << "model_id,category\n7\n";
  EXPECT_THROW(read_psb_dataset(dir), InvalidInput);  // a line without a category
  std::ofstream(dir / "MANIFEST.csv") << "model_id,category,n\n7,Cup,1\n";
  EXPECT_THROW(read_psb_dataset(dir), InvalidInput);  // no mesh
  std::ofstream(dir / "off" / "7.off") << "OFF\n0 0 0\n";
  EXPECT_THROW(read_psb_dataset(dir), InvalidInput);  // no segmentation
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reliefseg
