#pragma once

// The JSON shapes of the library's results that more than one subcommand reports.

#include <nlohmann/json.hpp>
#include <span>
#include <string>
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

/// What a classification's own figures say against it: an r under half the texture period
/// estimated on the background spots (the balls see part of the texture's pattern; the
/// default r of 8 edges is 0.42 of the scenes' 4 mm period at 230k vertices, where
/// classification fails). In classification.json's `problems` and extract's.
std::vector<std::string> classification_problems(const ReliefClassification& r);

/// Per-vertex colours of 0/1 relief labels: orange relief, grey background.
std::vector<Rgb> relief_colours(std::span<const int> labels);

}  // namespace cli
}  // namespace reliefseg
