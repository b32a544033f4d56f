#include "training_samples.h"

#include <fmt/format.h>

#include <algorithm>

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

TrainingSamples training_samples(const SpotVertices& spots) {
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
  TrainingSamples samples{relief, std::vector<int>(relief.size(), 1), relief.size(),
                          background.size()};
  samples.vertices.insert(samples.vertices.end(), background.begin(), background.end());
  samples.labels.resize(samples.vertices.size(), 0);
  return samples;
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
