#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/core/npy.h"

namespace reliefseg::cli {

namespace {

struct ClassifyCommand {
  std::string mesh, spots, out;
  ClassificationOptions options;
  bool svm_search = false;
};

nlohmann::json to_json(const ConfusionMatrix& c) {
  return {{"true_relief", c.true_relief},
          {"false_relief", c.false_relief},
          {"false_background", c.false_background},
          {"true_background", c.true_background}};
}

nlohmann::json to_json(const FeatureId& id) {
  return {{"id", id.index()}, {"name", id.name()}, {"description", id.description()}};
}

nlohmann::json report(const ClassifyCommand& command, const std::string& strategy,
                      const ReliefClassification& r, std::size_t vertices, double total) {
  nlohmann::json features = nlohmann::json::array(), trace = nlohmann::json::array();
  for (const FeatureId& id : r.features) features.push_back(to_json(id));
  for (const SelectionStep& step : r.selection_trace) {
    trace.push_back({{"move", step.move == SelectionStep::Move::Add ? "add" : "remove"},
                     {"feature", FeatureId::from_index(int(step.column)).name()},
                     {"kappa", step.kappa}});
  }
  nlohmann::json outliers = nlohmann::json::array();
  for (Vertex v : r.outliers) outliers.push_back(v.idx());
  nlohmann::json json = {
      {"mesh", command.mesh},
      {"spots", command.spots},
      {"vertices", vertices},
      {"relief_vertices", std::count(r.labels.begin(), r.labels.end(), 1)},
      {"radius", r.radius},
      {"balls",
       command.options.texture.neighbourhood == Neighbourhood::Geodesic ? "geodesic" : "euclidean"},
      {"selection", strategy},
      {"features", features},
      {"svm",
       {{"kernel", "rbf"},
        {"c", r.svm.c},
        {"gamma", r.svm.gamma},
        {"tuning", command.svm_search ? "grid search" : "defaults"},
        {"support_vectors", r.support_vectors}}},
      {"training",
       {{"relief_vertices", r.relief_samples},
        {"background_vertices", r.background_samples},
        {"search_samples", r.search_samples},
        {"folds", command.options.folds},
        {"seed", command.options.seed}}},
      {"regions", command.options.regions == RegionFilter::Marked ? "marked" : "all"},
      {"region_gap", command.options.region_gap},
      {"kappa", {{"training", r.training_kappa}, {"cross_validation", r.cv_kappa}}},
      {"confusion",
       {{"training", to_json(r.training_confusion)},
        {"cross_validation", to_json(r.cv_confusion)}}},
      {"outliers", outliers},
      {"seconds",
       {{"training_features", r.seconds.training_features},
        {"selection", r.seconds.selection},
        {"training", r.seconds.training},
        {"mesh_features", r.seconds.mesh_features},
        {"prediction", r.seconds.prediction},
        {"total", total}}}};
  if (!trace.empty()) json["sffs_trace"] = trace;
  if (!r.feature_kappas.empty()) json["feature_kappas"] = r.feature_kappas;
  return json;
}

void write_outputs(const ClassifyCommand& command, const BuiltMesh& built,
                   const ReliefClassification& r, const nlohmann::json& json) {
  const SurfaceMesh& mesh = built.mesh;
  const std::filesystem::path dir = command.out;
  create_output_folder(dir);
  std::vector<Rgb> colours(r.labels.size());
  for (std::size_t i = 0; i < colours.size(); ++i) {
    colours[i] = r.labels[i] ? Rgb{230, 140, 40} : Rgb{170, 170, 170};
  }
  for (Vertex v : r.outliers) colours[v.idx()] = Rgb{220, 0, 220};
  const std::span<const int> labels = of_input_vertices(std::span(r.labels), built);
  write_labels(dir / "classification.txt", labels);
  write_mesh(dir / "classification.ply", mesh,
             {.vertex_colors = colours, .vertex_labels = r.labels});
  write_npy(dir / "decision_values.npy", r.decision_values.head(Eigen::Index(labels.size())));
  write_file_atomically(dir / "classification.json", json.dump(1) + "\n");
}

}  // namespace

void register_classify(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<ClassifyCommand>();
  CLI::App* command = app.add_subcommand(
      "classify",
      "Classify every vertex as relief or background (paper 000 §4.2): texture features at the "
      "training spots, feature selection, an RBF SVM (LIBSVM), and the selected features on "
      "the whole mesh");
  command->add_option("MESH", c->mesh, "mesh file")->required();
  command->add_option("--spots", c->spots, "training spots (spots.json)")->required();
  command->add_option("-o,--out", c->out, "output folder")->required();
  add_classifier_options(*command, c->options, c->svm_search);
  command->callback([c, &global] {
    const auto start = std::chrono::steady_clock::now();
    ProgressBar progress(global, 6);
    progress.stage("reading " + c->mesh);
    const BuiltMesh built = read_mesh(c->mesh);
    const SpotVertices spots = resolve_spots(built.mesh, read_spots(c->spots));
    ClassificationOptions options = c->options;
    options.tuning = c->svm_search ? SvmTuning::GridSearch : SvmTuning::Defaults;
    options.progress = [&](std::string_view stage) { progress.stage(std::string(stage)); };
    const ReliefClassification r = classify_relief(built.mesh, spots, options);
    progress.stage("writing " + c->out);
    const std::string strategy = strategy_name(options.strategy);
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_outputs(*c, built, r, report(*c, strategy, r, built.mesh.n_vertices(), total));
    std::string names;
    for (const FeatureId& id : r.features) names += (names.empty() ? "" : ",") + id.name();
    spdlog::info(
        "{} of {} vertices relief; features {}; kappa {:.3f} on the training vertices, {:.3f} "
        "by {}-fold cross-validation; {} outlier training vertices; {:.1f} s; written to {}",
        std::count(r.labels.begin(), r.labels.end(), 1), r.labels.size(),
        r.features.size() > 12 ? fmt::format("({} of them)", r.features.size()) : names,
        r.training_kappa, r.cv_kappa, options.folds, r.outliers.size(), total, c->out);
  });
}

}  // namespace reliefseg::cli
