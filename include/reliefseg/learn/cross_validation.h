#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "reliefseg/learn/confusion_matrix.h"
#include "reliefseg/learn/svm_classifier.h"

namespace reliefseg {

/// The fold (0 .. folds-1) of every sample, stratified: each class's samples are shuffled with
/// `seed` and dealt to the folds in turn, so every fold holds both classes in the data's
/// proportion. Our own split: LIBSVM's cross-validation draws from the global rand().
/// \throw InvalidInput if folds < 2 or a class has fewer samples than folds.
std::vector<int> stratified_folds(std::span<const int> labels, int folds, std::uint64_t seed);

/// At most `max_samples` sample indices, drawn with `seed` in each class's proportion (at least
/// one per present class), in increasing order; every index when there are not more.
std::vector<Eigen::Index> stratified_subset(std::span<const int> labels, std::size_t max_samples,
                                            std::uint64_t seed);

/// An SVM to assess: the feature columns it sees and its parameters.
struct SvmCandidate {
  std::vector<Eigen::Index> columns;
  SvmParameters parameters;
};

/// The k-fold cross-validated confusion matrix of each candidate on `x` (#samples by
/// #features), every held-out sample predicted by the model trained on the other folds. All
/// (candidate, fold) trainings run in parallel (OpenMP); results do not depend on the schedule.
/// \throw InvalidInput as SvmClassifier::train, or if a fold is out of range or a column unknown.
std::vector<ConfusionMatrix> cross_validate(const Eigen::MatrixXd& x, std::span<const int> labels,
                                            std::span<const int> folds,
                                            std::span<const SvmCandidate> candidates);

/// The confusion matrix of each candidate trained on every sample and scored on the same
/// samples (the training-set figure paper 000 reports; optimistic). Candidates run in parallel.
/// \throw InvalidInput as cross_validate.
std::vector<ConfusionMatrix> training_confusions(const Eigen::MatrixXd& x,
                                                 std::span<const int> labels,
                                                 std::span<const SvmCandidate> candidates);

/// Kappa (paper 000 eq. 13) of each candidate's cross-validated predictions.
std::vector<double> cross_validated_kappas(const Eigen::MatrixXd& x, std::span<const int> labels,
                                           std::span<const int> folds,
                                           std::span<const SvmCandidate> candidates);

/// cross_validated_kappas up to the first candidate (in order) whose kappa is 1, which none
/// can beat; those after it get -infinity. The trainings still run in parallel, in order, and
/// a candidate's are skipped once one before it is known to be perfect; the kappas returned do
/// not depend on the schedule.
std::vector<double> cross_validated_kappas_until_perfect(const Eigen::MatrixXd& x,
                                                         std::span<const int> labels,
                                                         std::span<const int> folds,
                                                         std::span<const SvmCandidate> candidates);

}  // namespace reliefseg
