#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "reliefseg/relief/relief_classification.h"

namespace reliefseg::detail {

/// The spots' vertices as labelled samples: relief (1) first, then background (0), each once;
/// a stratified sample of them when there are more than the options' max_training_samples.
struct TrainingSamples {
  std::vector<Vertex> vertices;
  std::vector<int> labels;
  std::size_t relief = 0, background = 0;
  std::size_t spot_vertices = 0;  ///< before the sample
};

/// \throw InvalidInput if a class has fewer than kMinClassVertices vertices or a vertex lies
///        in spots of both classes.
TrainingSamples training_samples(const SpotVertices& spots, const ClassificationOptions& options);

/// \throw InvalidInput naming the first feature (column of `x`) constant over the samples.
void check_not_constant(const Eigen::MatrixXd& x, std::span<const FeatureId> features);

/// The stratified sample on which features are assessed, with its folds.
struct SearchSample {
  Eigen::MatrixXd x;
  std::vector<int> labels;
  std::vector<int> folds;
};

SearchSample search_sample(const Eigen::MatrixXd& x, std::span<const int> labels,
                           const ClassificationOptions& options);

}  // namespace reliefseg::detail
