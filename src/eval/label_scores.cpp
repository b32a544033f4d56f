#include "reliefseg/eval/label_scores.h"

#include <fmt/format.h>

#include "reliefseg/core/errors.h"

namespace reliefseg {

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
    c.add(truth[i] == 1, predicted[i] == 1);
  }
  scores.kappa = cohen_kappa(c);
  const std::size_t either = c.true_relief + c.false_relief + c.false_background;
  scores.iou = either == 0 ? 1.0 : double(c.true_relief) / double(either);
  scores.accuracy = double(c.true_relief + c.true_background) / double(c.total());
  return scores;
}

}  // namespace reliefseg
