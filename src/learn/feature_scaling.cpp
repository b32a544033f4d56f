#include "reliefseg/learn/feature_scaling.h"

namespace reliefseg {

FeatureScaling::FeatureScaling(const Eigen::MatrixXd& x)
    : min_(x.colwise().minCoeff().transpose()), scale_(x.cols()) {
  const Eigen::VectorXd max = x.colwise().maxCoeff().transpose();
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const double range = max(j) - min_(j);
    scale_(j) = range > 0 ? 2.0 / range : 0.0;
  }
}

}  // namespace reliefseg
