#include "reliefseg/texture/texture_feature_cache.h"

#include <fmt/format.h>

#include "reliefseg/core/errors.h"

namespace reliefseg {

void TextureFeatureCache::use(const TextureFeatureOptions& options) {
  if (!(options.radius > 0)) {
    throw InvalidInput(
        fmt::format("a feature cache needs the radius resolved, got {}", options.radius));
  }
  if (options.radius == radius_ && options.bins == bins_ &&
      options.neighbourhood == neighbourhood_) {
    return;
  }
  radius_ = options.radius;
  bins_ = options.bins;
  neighbourhood_ = options.neighbourhood;
  rows_.clear();
  columns_.clear();
}

FeatureMatrix TextureFeatureCache::features(const TextureFeatureOptions& options,
                                            std::span<const Vertex> at) {
  std::lock_guard lock(mutex_);
  use(options);
  std::vector<Vertex> missing;
  for (Vertex v : at) {
    if (v.idx() >= mesh_.n_vertices()) {
      throw InvalidInput(
          fmt::format("vertex {} is not one of the mesh's {}", v.idx(), mesh_.n_vertices()));
    }
    if (!rows_.contains(v.idx())) missing.push_back(v);
  }
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  if (!missing.empty()) {
    TextureFeatureOptions all = options;
    all.features.clear();
    const FeatureMatrix computed = texture_features(mesh_, all, missing);
    for (std::size_t i = 0; i < missing.size(); ++i) {
      rows_[missing[i].idx()] = computed.values.row(Eigen::Index(i));
    }
    stats_.rows_computed += missing.size();
  }
  FeatureMatrix out{.features = options.features.empty() ? all_features() : options.features,
                    .vertices = {at.begin(), at.end()},
                    .radius = options.radius};
  out.values.resize(Eigen::Index(at.size()), Eigen::Index(out.features.size()));
  for (std::size_t i = 0; i < at.size(); ++i) {
    const auto& row = rows_.at(at[i].idx());
    for (std::size_t j = 0; j < out.features.size(); ++j) {
      out.values(Eigen::Index(i), Eigen::Index(j)) = row(out.features[j].index());
    }
  }
  return out;
}

FeatureMatrix TextureFeatureCache::features(const TextureFeatureOptions& options) {
  std::lock_guard lock(mutex_);
  use(options);
  const std::vector<FeatureId> ids = options.features.empty() ? all_features() : options.features;
  TextureFeatureOptions missing = options;
  missing.features.clear();
  for (const FeatureId& id : ids) {
    if (!columns_.contains(id.index())) missing.features.push_back(id);
  }
  if (!missing.features.empty()) {
    const FeatureMatrix computed = texture_features(mesh_, missing);
    for (std::size_t j = 0; j < missing.features.size(); ++j) {
      columns_[missing.features[j].index()] = computed.values.col(Eigen::Index(j));
    }
    stats_.columns_computed += missing.features.size();
  }
  FeatureMatrix out{.features = ids, .radius = options.radius};
  out.vertices.reserve(mesh_.n_vertices());
  for (Vertex v : mesh_.vertices()) out.vertices.push_back(v);
  out.values.resize(Eigen::Index(mesh_.n_vertices()), Eigen::Index(ids.size()));
  for (std::size_t j = 0; j < ids.size(); ++j) {
    out.values.col(Eigen::Index(j)) = columns_.at(ids[j].index());
  }
  return out;
}

TextureFeatureCacheStats TextureFeatureCache::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace reliefseg
