#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "reliefseg/learn/svm_classifier.h"

namespace reliefseg {

struct GridPoint {
  SvmParameters parameters;
  double kappa = 0;  ///< cross-validated
};

struct GridSearchResult {
  GridPoint best;
  std::vector<GridPoint> grid;  ///< every point tried, C major
};

/// Grid search of (C, gamma) by k-fold cross-validated kappa, the LIBSVM guide's coarse grid
/// narrowed to features scaled to [-1, +1]: C = 2^-3, 2^-1, ..., 2^11 and gamma = 2^-9, 2^-7,
/// ..., 2^3. Ties go to the smaller C, then the smaller gamma. All trainings run in parallel.
/// \throw InvalidInput as cross_validate.
GridSearchResult grid_search_svm(const Eigen::MatrixXd& x, std::span<const int> labels,
                                 std::span<const int> folds);

}  // namespace reliefseg
