// End-to-end checks of `partition`: the Princeton benchmark models, the texture bands and the
// flat letters on grooves.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "reliefseg/core/io.h"
#include "reliefseg/eval/part_scores.h"
#include "reliefseg/eval/psb_dataset.h"
#include "reliefseg/parts/partition.h"
#include "reliefseg/synth/grooved_letters.h"
#include "reliefseg/synth/texture_bands.h"
#include "test_support.h"

namespace reliefseg {
namespace {

/// partition's mean scores over psb-dev's 19 models against their human segmentations, with k
/// the humans' most common count or, with `automatic`, chosen by partition.
PartScores psb_dev_scores(bool automatic) {
  const std::vector<PsbModel> models = read_psb_dataset(test::data_dir() / "psb-dev");
  EXPECT_EQ(models.size(), 19u);
  std::vector<PartScores> per_model;
  for (const PsbModel& model : models) {
    const SurfaceMesh mesh = read_mesh(model.mesh).mesh;
    PartitionOptions options;
    options.k = automatic ? 0 : model.most_common_count();
    const PartitionResult r = partition(mesh, options);
    std::vector<PartScores> scores;
    for (const auto& truth : model.truths) {
      scores.push_back(compare_segmentations(mesh, r.labels, truth));
    }
    per_model.push_back(average(scores));
  }
  return average(per_model);
}

TEST(PartitionOnPsb, RandIndexErrorAveragedOverTheModelsIsAtMost015) {
  const PartScores mean = psb_dev_scores(false);
  EXPECT_LE(mean.rand_index, 0.15);  // measured 0.135
  RecordProperty("rand_index_mean", fmt::format("{:.4f}", mean.rand_index));
}

TEST(PartitionOnPsb, WithTheAutomaticKTheRandIndexErrorIsAtMost018) {
  const PartScores mean = psb_dev_scores(true);
  EXPECT_LE(mean.rand_index, 0.18);  // measured 0.159 (0.199 by the largest drop alone)
  RecordProperty("rand_index_mean", fmt::format("{:.4f}", mean.rand_index));
}

TEST(PartitionOnTextureBands, ThreeTexturesWithoutAStepSplitIntoTheirBands) {
  const TextureBands bands = make_texture_bands({.vertices = 40000});
  PartitionOptions options;
  options.k = 3;
  options.coarse_faces = 10000;
  // Paper 001 Fig. 5(b): the texture term emphasised, c1 = c2 = 0.1; statistics over a disk
  // larger than the period (8 mm).
  options.distance.geodesic_weight = 0.1;
  options.distance.curvature_weight = 0.1;
  options.distance.texture_radius = 10;
  const PartitionResult r = partition(bands.mesh, options);
  // Per region, its faces by band (a face's band is its first corner's).
  std::map<int, std::array<std::size_t, 3>> counts;
  for (Face f : bands.mesh.faces()) {
    ++counts[r.labels[f.idx()]][bands.band[bands.mesh.face_vertices(f)[0].idx()]];
  }
  ASSERT_EQ(counts.size(), 3u);
  std::set<int> majority;
  for (const auto& [label, c] : counts) {
    const std::size_t total = c[0] + c[1] + c[2];
    const std::size_t best = std::max({c[0], c[1], c[2]});
    majority.insert(int(std::max_element(c.begin(), c.end()) - c.begin()));
    EXPECT_GT(double(best) / double(total), 0.9) << "region " << label;
  }
  EXPECT_EQ(majority.size(), 3u) << "one region per band";
}

TEST(PartitionOnGroovedLetters, FlatLettersSeparateFromTheGrooves) {
  // Paper 001 Fig. 5(c), with scanner noise: 2 mm grooves, letters with 10 mm strokes.
  const GroovedLetters scene = make_grooved_letters({.noise = 0.02});
  PartitionOptions options;
  options.k = 4;
  options.coarse_faces = 40000;  // the FS mesh must follow the 2 mm grooves
  options.distance.geodesic_weight = 0.05;
  options.distance.curvature_weight = 0.05;
  options.distance.texture_radius = 3;  // 1.5 periods
  options.distance.texture_floor = 3;
  options.texture_sampling = TextureSampling::Input;
  options.smoothing.rounds = 0;  // its tension term shrinks the letters (docs/partition.md)
  const PartitionResult r = partition(scene.mesh, options);
  // Per face, its letter (0 = grooves) as most of its corners have it.
  std::vector<int> truth(scene.mesh.n_faces());
  std::map<int, std::array<std::size_t, 4>> counts;  // region -> faces per letter
  std::array<std::size_t, 4> totals{};
  for (Face f : scene.mesh.faces()) {
    const auto [a, b, c] = scene.mesh.face_vertices(f);
    const int x = scene.letter[a.idx()], y = scene.letter[b.idx()], z = scene.letter[c.idx()];
    truth[f.idx()] = (x == y || x == z) ? x : y;
    ++counts[r.labels[f.idx()]][truth[f.idx()]];
    ++totals[truth[f.idx()]];
  }
  ASSERT_EQ(counts.size(), 4u);
  std::set<int> letter_regions;
  for (int letter = 1; letter <= 3; ++letter) {
    int region = -1;
    for (const auto& [label, c] : counts) {
      if (region < 0 || c[letter] > counts[region][letter]) region = label;
    }
    const auto& c = counts[region];
    const double purity = double(c[letter]) / double(c[0] + c[1] + c[2] + c[3]);
    EXPECT_GT(purity, 0.95) << "letter " << letter;
    EXPECT_GT(double(c[letter]) / double(totals[letter]), 0.8) << "letter " << letter;
    letter_regions.insert(region);
  }
  ASSERT_EQ(letter_regions.size(), 3u) << "one region per letter";
  for (const auto& [label, c] : counts) {
    if (!letter_regions.contains(label)) {
      EXPECT_GT(double(c[0]) / double(totals[0]), 0.98) << "the grooves keep together";
    }
  }
  const double rand_error = compare_segmentations(scene.mesh, r.labels, truth).rand_index;
  EXPECT_LT(rand_error, 0.1);
  RecordProperty("rand_index", fmt::format("{:.4f}", rand_error));
}

}  // namespace
}  // namespace reliefseg
