#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "reliefseg/learn/svm_classifier.h"

namespace reliefseg {

/// One move of the search: a column added or removed, and the kappa of the set it left.
struct SelectionStep {
  enum class Move { Add, Remove };
  Move move = Move::Add;
  Eigen::Index column = 0;
  double kappa = 0;
};

struct FeatureSubset {
  std::vector<Eigen::Index> columns;  ///< in the order they were added
  double kappa = 0;                   ///< cross-validated kappa of `columns`
  std::vector<SelectionStep> trace;
  std::size_t evaluations = 0;  ///< feature sets assessed (each a k-fold cross-validation)
};

struct SffsOptions {
  SvmParameters svm;             ///< gamma 0 = 1 / #features of each assessed set
  std::size_t max_features = 0;  ///< stop adding at this many; 0 = no cap
};

/// Sequential floating forward search (paper 000 §4.2.2, after Pudil et al.) with the k-fold
/// cross-validated kappa (eq. 13) of an RBF SVM as criterion: add the best column while that
/// improves the current set's kappa; after each addition remove the column whose removal
/// gives the best smaller set, while that beats the best set of that size seen so far. Ties go
/// to the lowest column. Each step's candidate sets are assessed in parallel, in column order,
/// up to the first that reaches kappa 1, which none can beat (the search then ends).
/// \throw InvalidInput as cross_validate.
FeatureSubset sffs(const Eigen::MatrixXd& x, std::span<const int> labels,
                   std::span<const int> folds, const SffsOptions& options = {});

/// The cross-validated kappa of an SVM on each single column (paper 000 Table 2).
std::vector<double> single_feature_kappas(const Eigen::MatrixXd& x, std::span<const int> labels,
                                          std::span<const int> folds,
                                          const SvmParameters& svm = {});

}  // namespace reliefseg
