#pragma once

#include <span>

#include "reliefseg/learn/confusion_matrix.h"

namespace reliefseg {

struct LabelScores {
  ConfusionMatrix confusion;
  double kappa = 0;     ///< Cohen's kappa (paper 000 eq. 13)
  double iou = 0;       ///< intersection over union of the relief class
  double accuracy = 0;  ///< observed agreement p_o
};

/// Scores predicted 0/1 labels against the truth.
/// \throw InvalidInput if the sizes differ, the input is empty or a label is not 0 or 1.
LabelScores score_labels(std::span<const int> truth, std::span<const int> predicted);

}  // namespace reliefseg
