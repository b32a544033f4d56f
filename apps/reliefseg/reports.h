#pragma once

// The JSON shapes of the library's results that more than one subcommand reports.

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "reliefseg/core/io.h"
#include "reliefseg/relief/relief_classification.h"
#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg {

void to_json(nlohmann::json& j, const ConfusionMatrix& c);
void to_json(nlohmann::json& j, const FeatureId& id);
void to_json(nlohmann::json& j, const EvolutionReport& r);

namespace cli {

/// A classification as `classify` writes it in classification.json and `extract` in its
/// report (docs/formats.md): what was chosen, the kappas, the confusion matrices, the outlier
/// training vertices and the seconds per stage.
nlohmann::json classification_json(const ReliefClassification& r,
                                   const ClassificationOptions& options);

/// Per-vertex colours of 0/1 relief labels: orange relief, grey background.
std::vector<Rgb> relief_colours(std::span<const int> labels);

}  // namespace cli
}  // namespace reliefseg
