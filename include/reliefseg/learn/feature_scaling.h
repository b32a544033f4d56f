#pragma once

#include <Eigen/Core>

namespace reliefseg {

/// Linear scaling of each feature (column) to [-1, +1] over the data it was fitted on (paper 000
/// §4.2.1 step 2, the LIBSVM guide's svm-scale). A column constant over that data carries no
/// information and maps to 0.
class FeatureScaling {
 public:
  FeatureScaling() = default;
  /// Fits the per-column ranges of `x` (#samples by #features).
  explicit FeatureScaling(const Eigen::MatrixXd& x);

  /// Scales one sample (a row of #features values); values outside the fitted range map
  /// outside [-1, +1], as svm-scale does.
  double scale(Eigen::Index column, double value) const {
    return scale_(column) == 0 ? 0.0 : (value - min_(column)) * scale_(column) - 1.0;
  }
  Eigen::Index dimension() const { return min_.size(); }

 private:
  Eigen::VectorXd min_;
  Eigen::VectorXd scale_;  // 2 / (max - min), or 0 for a constant column
};

}  // namespace reliefseg
