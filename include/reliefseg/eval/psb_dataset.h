#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace reliefseg {

/// One model of a Princeton Segmentation Benchmark folder and its human segmentations.
struct PsbModel {
  std::string id, category;
  std::filesystem::path mesh;            ///< off/<id>.off
  std::vector<std::vector<int>> truths;  ///< seg/<id>/<id>_<j>.seg, in j order
  /// The most common segment count among the human segmentations (the smaller on a tie): the
  /// k the benchmark gives algorithms that need one.
  std::size_t most_common_count() const;
};

/// The models listed in `dir`/MANIFEST.csv (model_id,category,... per line after a header), as
/// laid out in ../shared/data/psb-dev.
/// \throw InvalidInput if the manifest, a mesh or a segmentation is missing or malformed.
std::vector<PsbModel> read_psb_dataset(const std::filesystem::path& dir);

}  // namespace reliefseg
