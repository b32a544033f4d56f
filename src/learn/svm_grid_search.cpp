#include "reliefseg/learn/svm_grid_search.h"

#include <cmath>

#include "reliefseg/learn/cross_validation.h"

namespace reliefseg {

GridSearchResult grid_search_svm(const Eigen::MatrixXd& x, std::span<const int> labels,
                                 std::span<const int> folds) {
  std::vector<Eigen::Index> columns(std::size_t(x.cols()));
  for (Eigen::Index j = 0; j < x.cols(); ++j) columns[std::size_t(j)] = j;
  std::vector<SvmCandidate> candidates;
  for (int log2_c = -3; log2_c <= 11; log2_c += 2) {
    for (int log2_gamma = -9; log2_gamma <= 3; log2_gamma += 2) {
      candidates.push_back({columns, {std::ldexp(1.0, log2_c), std::ldexp(1.0, log2_gamma)}});
    }
  }
  const std::vector<double> kappas = cross_validated_kappas(x, labels, folds, candidates);
  GridSearchResult result;
  result.best.kappa = -2;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    result.grid.push_back({candidates[i].parameters, kappas[i]});
    if (kappas[i] > result.best.kappa) result.best = result.grid.back();
  }
  return result;
}

}  // namespace reliefseg
