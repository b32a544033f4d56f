#include "training_samples.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reliefseg/core/errors.h"
#include "reliefseg/learn/cross_validation.h"

namespace reliefseg::detail {

namespace {

std::vector<Vertex> sorted_unique(std::vector<Vertex> vertices) {
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

}  // namespace

TrainingSamples training_samples(const SpotVertices& spots, const ClassificationOptions& options) {
  const std::vector<Vertex> relief = sorted_unique(spots.relief);
  const std::vector<Vertex> background = sorted_unique(spots.background);
  std::vector<Vertex> both;
  std::set_intersection(relief.begin(), relief.end(), background.begin(), background.end(),
                        std::back_inserter(both));
  if (!both.empty()) {
    throw InvalidInput(fmt::format(
        "{} vertices (vertex {} first) lie in both a relief and a background spot: spots of "
        "the two classes must not overlap",
        both.size(), both.front().idx()));
  }
  for (const auto& [members, name] : {std::pair{&relief, "relief"}, {&background, "background"}}) {
    if (members->size() < kMinClassVertices) {
      throw InvalidInput(fmt::format(
          "the {} spots cover {} vertices; a class needs at least {} (larger or more spots)", name,
          members->size(), kMinClassVertices));
    }
  }
  TrainingSamples all{relief, std::vector<int>(relief.size(), 1), relief.size(), background.size(),
                      relief.size() + background.size()};
  all.vertices.insert(all.vertices.end(), background.begin(), background.end());
  all.labels.resize(all.vertices.size(), 0);
  if (options.max_training_samples < 2 * kMinClassVertices) {
    throw InvalidInput(fmt::format("max_training_samples {} is under {} (two classes of {})",
                                   options.max_training_samples, 2 * kMinClassVertices,
                                   kMinClassVertices));
  }
  if (all.vertices.size() <= options.max_training_samples) return all;
  // Each class in its share of the cap, but at least a tenth of it (or all it has): a small
  // class keeps enough samples for the folds (the sum may pass the cap by that tenth).
  const std::size_t cap = options.max_training_samples;
  const auto quota = [&](std::size_t members) {
    return std::clamp<std::size_t>(
        std::size_t(std::lround(double(cap) * double(members) / double(all.vertices.size()))),
        std::min(members, cap / 10), members);
  };
  const std::size_t relief_quota = quota(all.relief), background_quota = quota(all.background);
  TrainingSamples sample{.spot_vertices = all.spot_vertices};
  const auto draw = [&](std::span<const Vertex> members, std::size_t count, int label) {
    const std::vector<int> same(members.size(), label);
    for (Eigen::Index i : stratified_subset(same, count, options.seed)) {
      sample.vertices.push_back(members[std::size_t(i)]);
      sample.labels.push_back(label);
    }
  };
  draw(relief, relief_quota, 1);
  draw(background, background_quota, 0);
  sample.relief = relief_quota;
  sample.background = background_quota;
  return sample;
}

void check_not_constant(const Eigen::MatrixXd& x, std::span<const FeatureId> features) {
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const double low = x.col(j).minCoeff();
    if (x.col(j).maxCoeff() == low) {
      const FeatureId& id = features[std::size_t(j)];
      throw InvalidInput(fmt::format(
          "feature {} ({}) is constant ({:.6g}) over the {} training vertices: it cannot "
          "separate the classes; use other features or mark other spots",
          id.name(), id.description(), low, x.rows()));
    }
  }
}

SearchSample search_sample(const Eigen::MatrixXd& x, std::span<const int> labels,
                           const ClassificationOptions& options) {
  const std::vector<Eigen::Index> rows =
      stratified_subset(labels, options.search_samples, options.seed);
  SearchSample sample{x(rows, Eigen::all), {}, {}};
  for (Eigen::Index row : rows) sample.labels.push_back(labels[std::size_t(row)]);
  sample.folds = stratified_folds(sample.labels, options.folds, options.seed);
  return sample;
}

}  // namespace reliefseg::detail
