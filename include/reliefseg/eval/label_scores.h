#pragma once

#include <cstddef>
#include <span>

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
};

struct LabelScores {
  ConfusionMatrix confusion;
  double kappa = 0;     ///< Cohen's kappa (paper 000 eq. 13)
  double iou = 0;       ///< intersection over union of the relief class
  double accuracy = 0;  ///< observed agreement p_o
};

/// Cohen's kappa = (p_o - p_e) / (1 - p_e), p_o the observed agreement and p_e the agreement
/// expected from the marginals (paper 000 eq. 13). 1 when both labellings are one same class.
double cohen_kappa(const ConfusionMatrix& confusion);

/// Scores predicted 0/1 labels against the truth.
/// \throw InvalidInput if the sizes differ, the input is empty or a label is not 0 or 1.
LabelScores score_labels(std::span<const int> truth, std::span<const int> predicted);

}  // namespace reliefseg
