#pragma once

#include <cstddef>

namespace reliefseg {

/// Counts of a two-class labelling against the truth (paper 000 Table 1); 1 = relief.
struct ConfusionMatrix {
  std::size_t true_relief = 0;       ///< predicted relief, truly relief
  std::size_t false_relief = 0;      ///< predicted relief, truly background
  std::size_t false_background = 0;  ///< predicted background, truly relief
  std::size_t true_background = 0;   ///< predicted background, truly background

  std::size_t total() const {
    return true_relief + false_relief + false_background + true_background;
  }
  /// Counts one element.
  void add(bool truly_relief, bool predicted_relief) {
    ++(truly_relief ? (predicted_relief ? true_relief : false_background)
                    : (predicted_relief ? false_relief : true_background));
  }
  ConfusionMatrix& operator+=(const ConfusionMatrix& other) {
    true_relief += other.true_relief;
    false_relief += other.false_relief;
    false_background += other.false_background;
    true_background += other.true_background;
    return *this;
  }
};

/// Cohen's kappa = (p_o - p_e) / (1 - p_e), p_o the observed agreement and p_e the agreement
/// expected from the marginals (paper 000 eq. 13). 1 when both labellings are one same class.
double cohen_kappa(const ConfusionMatrix& confusion);

}  // namespace reliefseg
