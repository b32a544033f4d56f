#include "reliefseg/learn/confusion_matrix.h"

namespace reliefseg {

double cohen_kappa(const ConfusionMatrix& c) {
  const double n = double(c.total());
  if (n == 0) return 0;
  const double observed = double(c.true_relief + c.true_background) / n;
  const double predicted_relief = double(c.true_relief + c.false_relief) / n;
  const double truly_relief = double(c.true_relief + c.false_background) / n;
  const double expected =
      predicted_relief * truly_relief + (1 - predicted_relief) * (1 - truly_relief);
  if (expected >= 1) return 1;  // both labellings are one same class: perfect agreement
  return (observed - expected) / (1 - expected);
}

}  // namespace reliefseg
