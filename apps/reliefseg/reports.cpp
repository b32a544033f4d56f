#include "reports.h"

#include <fmt/format.h>

#include "enum_names.h"

namespace reliefseg {

void to_json(nlohmann::json& j, const ConfusionMatrix& c) {
  j = {{"true_relief", c.true_relief},
       {"false_relief", c.false_relief},
       {"false_background", c.false_background},
       {"true_background", c.true_background}};
}

void to_json(nlohmann::json& j, const FeatureId& id) {
  j = {{"id", id.index()}, {"name", id.name()}, {"description", id.description()}};
}

void to_json(nlohmann::json& j, const EvolutionReport& r) {
  j = {{"iterations", r.iterations},
       {"converged", r.converged},
       {"moves", r.moves},
       {"seconds", r.seconds}};
}

namespace cli {

std::vector<std::string> classification_problems(const ReliefClassification& r) {
  const double period = r.texture_period.period;
  if (!(period > 0) || r.radius >= 0.5 * period) return {};
  return {fmt::format(
      "r = {:.3g} is under half the texture period estimated on the background spots ({:.3g}): "
      "the features see only part of the texture's pattern (-r sets r)",
      r.radius, period)};
}

nlohmann::json classification_json(const ReliefClassification& r,
                                   const ClassificationOptions& options) {
  nlohmann::json trace = nlohmann::json::array();
  for (const SelectionStep& step : r.selection_trace) {
    trace.push_back({{"move", step.move},
                     {"feature", FeatureId::from_index(int(step.column)).name()},
                     {"kappa", step.kappa}});
  }
  nlohmann::json outliers = nlohmann::json::array();
  for (Vertex v : r.outliers) outliers.push_back(v.idx());
  nlohmann::json json = {
      {"relief_vertices", std::count(r.labels.begin(), r.labels.end(), 1)},
      {"radius", r.radius},
      {"texture_period",
       {{"period", r.texture_period.period},
        {"lag", r.texture_period.lag},
        {"peaked", r.texture_period.peaked},
        {"spots", r.texture_period.spots},
        {"pairs", r.texture_period.pairs}}},
      {"problems", classification_problems(r)},
      {"balls", options.texture.neighbourhood},
      {"selection", options.strategy},
      {"features", r.features},
      {"svm",
       {{"kernel", "rbf"},
        {"c", r.svm.c},
        {"gamma", r.svm.gamma},
        {"tuning", options.tuning},
        {"support_vectors", r.support_vectors}}},
      {"training",
       {{"spot_vertices", r.spot_vertices},
        {"relief_vertices", r.relief_samples},
        {"background_vertices", r.background_samples},
        {"search_samples", r.search_samples},
        {"folds", options.folds},
        {"seed", options.seed}}},
      {"regions", options.regions},
      {"region_gap", options.region_gap},
      {"kappa", {{"training", r.training_kappa}, {"cross_validation", r.cv_kappa}}},
      {"confusion", {{"training", r.training_confusion}, {"cross_validation", r.cv_confusion}}},
      {"outliers", outliers},
      {"seconds",
       {{"training_features", r.seconds.training_features},
        {"selection", r.seconds.selection},
        {"training", r.seconds.training},
        {"mesh_features", r.seconds.mesh_features},
        {"prediction", r.seconds.prediction}}}};
  if (!trace.empty()) json["sffs_trace"] = trace;
  if (!r.feature_kappas.empty()) json["feature_kappas"] = r.feature_kappas;
  return json;
}

std::vector<Rgb> relief_colours(std::span<const int> labels) {
  std::vector<Rgb> colours(labels.size());
  for (std::size_t i = 0; i < colours.size(); ++i) {
    colours[i] = labels[i] ? Rgb{230, 140, 40} : Rgb{170, 170, 170};
  }
  return colours;
}

}  // namespace cli
}  // namespace reliefseg
