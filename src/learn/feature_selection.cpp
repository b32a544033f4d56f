#include "reliefseg/learn/feature_selection.h"

#include <algorithm>
#include <limits>

#include "reliefseg/learn/cross_validation.h"

namespace reliefseg {

namespace {

struct Best {
  std::size_t index = 0;
  double kappa = -std::numeric_limits<double>::infinity();
};

/// The first of the highest kappas.
Best best_of(const std::vector<double>& kappas) {
  Best best;
  for (std::size_t i = 0; i < kappas.size(); ++i) {
    if (kappas[i] > best.kappa) best = {i, kappas[i]};
  }
  return best;
}

class Sffs {
 public:
  Sffs(const Eigen::MatrixXd& x, std::span<const int> labels, std::span<const int> folds,
       const SffsOptions& options)
      : x_(x),
        labels_(labels),
        folds_(folds),
        options_(options),
        best_by_size_(std::size_t(x.cols()) + 1, -std::numeric_limits<double>::infinity()) {}

  FeatureSubset run() {
    const std::size_t cap = options_.max_features == 0
                                ? std::size_t(x_.cols())
                                : std::min(options_.max_features, std::size_t(x_.cols()));
    while (result_.columns.size() < cap && add()) {
      while (result_.columns.size() > 2 && remove()) {
      }
    }
    return std::move(result_);
  }

 private:
  /// Steps 2-7: adds the best column if it improves the current set.
  bool add() {
    if (!result_.columns.empty() && result_.kappa >= 1) return false;  // nothing can beat it
    std::vector<std::vector<Eigen::Index>> sets;
    for (Eigen::Index column = 0; column < x_.cols(); ++column) {
      if (std::find(result_.columns.begin(), result_.columns.end(), column) !=
          result_.columns.end()) {
        continue;
      }
      sets.push_back(result_.columns);
      sets.back().push_back(column);
    }
    const std::vector<double> kappas = assess(sets);
    const Best best = best_of(kappas);
    if (!result_.columns.empty() && !(best.kappa > result_.kappa)) return false;
    const Eigen::Index added = sets[best.index].back();
    accept(SelectionStep::Move::Add, std::move(sets[best.index]), added, best.kappa);
    return true;
  }

  /// Steps 8-14: removes the column whose removal gives the best smaller set, if that set
  /// beats every set of its size seen so far.
  bool remove() {
    std::vector<std::vector<Eigen::Index>> sets;
    for (std::size_t k = 0; k < result_.columns.size(); ++k) {
      sets.push_back(result_.columns);
      sets.back().erase(sets.back().begin() + std::ptrdiff_t(k));
    }
    const std::vector<double> kappas = assess(sets);
    const Best best = best_of(kappas);
    if (!(best.kappa > best_by_size_[result_.columns.size() - 1])) return false;
    const Eigen::Index removed = result_.columns[best.index];
    accept(SelectionStep::Move::Remove, std::move(sets[best.index]), removed, best.kappa);
    return true;
  }

  void accept(SelectionStep::Move move, std::vector<Eigen::Index> columns, Eigen::Index column,
              double kappa) {
    result_.columns = std::move(columns);
    result_.kappa = kappa;
    result_.trace.push_back({move, column, kappa});
    double& best = best_by_size_[result_.columns.size()];
    best = std::max(best, kappa);
  }

  /// The sets' cross-validated kappas up to the first that reaches kappa 1: no set can beat
  /// it, and best_of takes the first of the highest, so the sets after it (-infinity) cannot
  /// change a choice. Spots that one feature separates are the common case: on training
  /// seeds 1-80 (116 of 160 runs) the first such feature is column 17 at the median, so 18 of
  /// the 81 single-feature sets are assessed.
  std::vector<double> assess(const std::vector<std::vector<Eigen::Index>>& sets) {
    std::vector<SvmCandidate> candidates;
    candidates.reserve(sets.size());
    for (const auto& columns : sets) candidates.push_back({columns, options_.svm});
    std::vector<double> kappas =
        cross_validated_kappas_until_perfect(x_, labels_, folds_, candidates);
    result_.evaluations += std::size_t(std::count_if(kappas.begin(), kappas.end(), [](double k) {
      return k > -std::numeric_limits<double>::infinity();
    }));
    return kappas;
  }

  const Eigen::MatrixXd& x_;
  std::span<const int> labels_;
  std::span<const int> folds_;
  const SffsOptions& options_;
  std::vector<double> best_by_size_;
  FeatureSubset result_;
};

}  // namespace

FeatureSubset sffs(const Eigen::MatrixXd& x, std::span<const int> labels,
                   std::span<const int> folds, const SffsOptions& options) {
  return Sffs(x, labels, folds, options).run();
}

std::vector<double> single_feature_kappas(const Eigen::MatrixXd& x, std::span<const int> labels,
                                          std::span<const int> folds, const SvmParameters& svm) {
  std::vector<SvmCandidate> candidates;
  for (Eigen::Index column = 0; column < x.cols(); ++column) candidates.push_back({{column}, svm});
  return cross_validated_kappas(x, labels, folds, candidates);
}

}  // namespace reliefseg
