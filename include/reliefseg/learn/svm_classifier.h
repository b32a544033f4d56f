#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>
#include <vector>

#include "reliefseg/learn/feature_scaling.h"

namespace reliefseg {

/// C-SVC parameters of the RBF kernel K(x, y) = exp(-gamma |x - y|^2) (paper 000 §4.2.1 step 3).
struct SvmParameters {
  double c = 1;      ///< penalty factor C (LIBSVM's default)
  double gamma = 0;  ///< kernel width; 0 = 1 / #features (LIBSVM's default)
};

/// A two-class RBF support vector machine trained with LIBSVM (paper 000 §4.2.1): labels 1
/// (relief) and 0 (background); features scaled to [-1, +1] over the training samples, the
/// same scaling applied at prediction. Training is deterministic (no shuffling, no probability
/// model) and prints nothing; independent trainings and predictions may run in parallel.
class SvmClassifier {
 public:
  /// Trains on the rows of `x` (#samples by #features).
  /// \throw InvalidInput if `x` is empty or not finite, the sizes differ, a label is not 0 or
  ///        1, or only one class is present; SolverError if LIBSVM refuses the parameters.
  static SvmClassifier train(const Eigen::MatrixXd& x, std::span<const int> labels,
                             const SvmParameters& parameters = {});

  SvmClassifier(SvmClassifier&&) noexcept;
  SvmClassifier& operator=(SvmClassifier&&) noexcept;
  ~SvmClassifier();

  /// Decision value of every row of `x` (#samples by dimension()): positive for class 1. Rows
  /// run in parallel (OpenMP). \throw InvalidInput if the column count differs.
  Eigen::VectorXd decision_values(const Eigen::MatrixXd& x) const;
  /// 0/1 class of every row of `x`.
  std::vector<int> predict(const Eigen::MatrixXd& x) const;

  Eigen::Index dimension() const { return scaling_.dimension(); }
  /// The parameters used, gamma resolved.
  const SvmParameters& parameters() const { return parameters_; }
  int support_vectors() const;

 private:
  struct Model;
  SvmClassifier(std::unique_ptr<Model> model, FeatureScaling scaling, SvmParameters parameters);

  std::unique_ptr<Model> model_;
  FeatureScaling scaling_;
  SvmParameters parameters_;
};

}  // namespace reliefseg
