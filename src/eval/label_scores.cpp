#include "reliefseg/eval/label_scores.h"

#include <fmt/format.h>

#include "reliefseg/core/errors.h"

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

LabelScores score_labels(std::span<const int> truth, std::span<const int> predicted) {
  if (truth.size() != predicted.size()) {
    throw InvalidInput(
        fmt::format("{} true labels but {} predicted labels", truth.size(), predicted.size()));
  }
  if (truth.empty()) throw InvalidInput("no labels to score");
  LabelScores scores;
  ConfusionMatrix& c = scores.confusion;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    for (const auto& [label, name] :
         {std::pair{truth[i], "true"}, std::pair{predicted[i], "predicted"}}) {
      if (label != 0 && label != 1) {
        throw InvalidInput(fmt::format("{} label {} of element {} is not 0 or 1", name, label, i));
      }
    }
    if (predicted[i]) {
      truth[i] ? ++c.true_relief : ++c.false_relief;
    } else {
      truth[i] ? ++c.false_background : ++c.true_background;
    }
  }
  scores.kappa = cohen_kappa(c);
  const std::size_t either = c.true_relief + c.false_relief + c.false_background;
  scores.iou = either == 0 ? 1.0 : double(c.true_relief) / double(either);
  scores.accuracy = double(c.true_relief + c.true_background) / double(c.total());
  return scores;
}

}  // namespace reliefseg
