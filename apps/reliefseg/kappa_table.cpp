#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <array>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "reliefseg/relief/feature_kappa_table.h"

namespace reliefseg::cli {

namespace {

struct KappaTableCommand {
  std::string mesh, spots;
  ClassificationOptions options;
  bool json = false;
};

constexpr std::array<const char*, kMeasureCount> kRows = {"integral",   "mean",     "variance",
                                                          "energy",     "entropy",  "co-energy",
                                                          "co-entropy", "contrast", "homogeneity"};
constexpr std::array<const char*, 3> kProperties = {"Pl", "H", "Nd"};
constexpr std::array<const char*, 3> kBalls = {"r/4", "r/2", "r"};

/// Table 2's layout: rows are measures, columns property x ball; F_ij at row i, column j.
void print_grid(const std::string& title, const std::vector<double>& kappas) {
  fmt::print("{}\n{:<12}", title, "");
  for (const char* property : kProperties) {
    for (const char* ball : kBalls) fmt::print("{:>8}", fmt::format("{} {}", property, ball));
  }
  fmt::print("\n");
  for (int row = 0; row < kMeasureCount; ++row) {
    fmt::print("{:<12}", kRows[std::size_t(row)]);
    for (int column = 0; column < 9; ++column) {
      fmt::print("{:>8.3f}", kappas[std::size_t(9 * row + column)]);
    }
    fmt::print("\n");
  }
}

nlohmann::json to_json(const KappaTableCommand& command, const FeatureKappaTable& table) {
  nlohmann::json features = nlohmann::json::array();
  for (const FeatureId& id : all_features()) {
    features.push_back({{"id", id.index()},
                        {"name", id.name()},
                        {"description", id.description()},
                        {"kappa_cv", table.cv_kappa[std::size_t(id.index())]},
                        {"kappa_training", table.training_kappa[std::size_t(id.index())]}});
  }
  return {{"mesh", command.mesh},
          {"spots", command.spots},
          {"radius", table.radius},
          {"relief_vertices", table.relief_samples},
          {"background_vertices", table.background_samples},
          {"search_samples", table.search_samples},
          {"folds", command.options.folds},
          {"seed", command.options.seed},
          {"features", features}};
}

}  // namespace

void register_kappa_table(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<KappaTableCommand>();
  CLI::App* command = app.add_subcommand(
      "kappa-table",
      "Kappa of an RBF SVM trained on each single texture feature at the training spots, as "
      "the 9 x 9 grid of paper 000 Table 2 (rows: measures; columns: property x ball)");
  command->add_option("MESH", c->mesh, "mesh file")->required();
  command->add_option("--spots", c->spots, "training spots (spots.json)")->required();
  command->add_flag("--json", c->json, "print JSON instead of the grids");
  add_training_options(*command, c->options);
  command->callback([c, &global] {
    ProgressBar progress(global, 2);
    progress.stage("reading " + c->mesh);
    const BuiltMesh built = read_mesh(c->mesh);
    const SpotVertices spots = resolve_spots(built.mesh, read_spots(c->spots));
    progress.stage("training 81 single-feature SVMs");
    const FeatureKappaTable table = feature_kappa_table(built.mesh, spots, c->options);
    if (c->json) {
      fmt::print("{}\n", to_json(*c, table).dump(2));
      return;
    }
    const std::string sample = fmt::format(
        "{} of {} relief + {} background training vertices, r = {:.4g}", table.search_samples,
        table.relief_samples, table.background_samples, table.radius);
    print_grid(fmt::format("kappa by {}-fold cross-validation ({})", c->options.folds, sample),
               table.cv_kappa);
    fmt::print("\n");
    print_grid("kappa on the training vertices (optimistic; paper 000 Table 2 reports this)",
               table.training_kappa);
  });
}

}  // namespace reliefseg::cli
