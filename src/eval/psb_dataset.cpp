#include "reliefseg/eval/psb_dataset.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/label_io.h"

namespace reliefseg {

std::size_t PsbModel::most_common_count() const {
  std::map<std::size_t, int> votes;
  for (const auto& t : truths) ++votes[std::set<int>(t.begin(), t.end()).size()];
  if (votes.empty()) return 0;
  return std::max_element(votes.begin(), votes.end(),
                          [](const auto& x, const auto& y) { return x.second < y.second; })
      ->first;
}

std::vector<PsbModel> read_psb_dataset(const std::filesystem::path& dir) {
  std::istringstream manifest(read_file(dir / "MANIFEST.csv"));
  std::string line;
  std::getline(manifest, line);  // the header
  std::vector<PsbModel> models;
  for (int number = 2; std::getline(manifest, line); ++number) {
    if (line.empty()) continue;
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    if (a == 0 || a == std::string::npos || b == std::string::npos) {
      throw InvalidInput(fmt::format("{}: line {}: expected model_id,category,...",
                                     (dir / "MANIFEST.csv").string(), number));
    }
    PsbModel m{line.substr(0, a),
               line.substr(a + 1, b - a - 1),
               dir / "off" / (line.substr(0, a) + ".off"),
               {}};
    if (!std::filesystem::exists(m.mesh)) {
      throw InvalidInput(fmt::format("{}: missing", m.mesh.string()));
    }
    for (int j = 0;; ++j) {
      const auto path = dir / "seg" / m.id / fmt::format("{}_{}.seg", m.id, j);
      if (!std::filesystem::exists(path)) break;
      m.truths.push_back(read_labels(path));
    }
    if (m.truths.empty()) {
      throw InvalidInput(fmt::format("{}: no segmentations for model {}", dir.string(), m.id));
    }
    models.push_back(std::move(m));
  }
  return models;
}

}  // namespace reliefseg
