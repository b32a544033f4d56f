#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "commands.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/core/npy.h"
#include "reliefseg/scan/proxy_classification.h"
#include "reports.h"

namespace reliefseg::cli {

namespace {

nlohmann::json report(const ClassifyCommand& command, const ScanClassification& scan,
                      std::size_t vertices, double total) {
  nlohmann::json json = classification_json(scan.classification, command.options);
  json["proxy"] = proxy_json(scan.proxy);
  json["mesh"] = command.mesh;
  json["spots"] = command.spots;
  json["vertices"] = vertices;
  json["seconds"]["total"] = total;
  return json;
}

void write_outputs(const ClassifyCommand& command, const BuiltMesh& built,
                   const ReliefClassification& r, const nlohmann::json& json) {
  const SurfaceMesh& mesh = built.mesh;
  const std::filesystem::path dir = command.out;
  start_output_set(dir, "classification.json", [](const std::string& name) {
    return name == "classification.txt" || name == "classification.ply" ||
           name == "decision_values.npy";
  });
  std::vector<Rgb> colours = relief_colours(r.labels);
  for (Vertex v : r.outliers) colours[v.idx()] = Rgb{220, 0, 220};
  const std::span<const int> labels = of_input_vertices(std::span(r.labels), built);
  write_labels(dir / "classification.txt", labels);
  write_mesh(dir / "classification.ply", mesh,
             {.vertex_colors = colours, .vertex_labels = r.labels});
  write_npy(dir / "decision_values.npy", r.decision_values.head(Eigen::Index(labels.size())));
  write_file_atomically(dir / "classification.json", json.dump(1) + "\n");
}

}  // namespace

CommandResult classify_mesh(StartTime start, const BuiltMesh& built, const ClassifyCommand& c,
                            const StageCallback& stage) {
  ClassificationOptions options = c.options;
  options.progress = [&](std::string_view name) { stage(std::string(name)); };
  const ScanClassification scan = classify_scan(built.mesh, c.training, options, c.proxy);
  const ReliefClassification& r = scan.classification;
  stage("writing " + c.out);
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json json = report(c, scan, built.mesh.n_vertices(), total);
  write_outputs(c, built, r, json);
  for (const std::string& problem : classification_problems(r)) spdlog::warn("{}", problem);
  std::string names;
  for (const FeatureId& id : r.features) names += (names.empty() ? "" : ",") + id.name();
  spdlog::info(
      "{} of {} vertices relief{}; features {}; kappa {:.3f} on the training vertices, {:.3f} "
      "by {}-fold cross-validation; {} outlier training vertices; {:.1f} s; written to {}",
      std::count(r.labels.begin(), r.labels.end(), 1), r.labels.size(),
      scan.proxy.mesh
          ? fmt::format(" (classified on a proxy of {} vertices)", scan.proxy.mesh->n_vertices())
          : "",
      r.features.size() > 12 ? fmt::format("({} of them)", r.features.size()) : names,
      r.training_kappa, r.cv_kappa, options.folds, r.outliers.size(), total, c.out);
  std::vector<float> outliers(r.labels.size(), 0.0f);
  for (Vertex v : r.outliers) outliers[v.idx()] = 1.0f;
  return {.report = std::move(json),
          .values = {{"labels", {r.labels.begin(), r.labels.end()}},
                     {"decision_values", {r.decision_values.begin(), r.decision_values.end()}},
                     {"outliers", std::move(outliers)}}};
}

void register_classify(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<ClassifyCommand>();
  CLI::App* command = app.add_subcommand(
      "classify",
      "Classify every vertex as relief or background (paper 000 §4.2): texture features at the "
      "training spots, feature selection, an RBF SVM (LIBSVM), and the selected features on "
      "the whole mesh (on a proxy of a scan much finer than its texture needs)");
  command->add_option("MESH", c->mesh, "mesh file")->required();
  command->add_option("--spots", c->spots, "training spots (spots.json)")->required();
  command->add_option("-o,--out", c->out, "output folder")->required();
  add_classifier_options(*command, c->options);
  command->add_flag(
      "!--no-proxy", c->proxy.enabled,
      "classify the mesh itself even where it is much finer than the texture needs (by "
      "default such a scan is remeshed to a twelfth of the texture period measured on the "
      "background spots, classified there, and each vertex takes the values at its closest "
      "point on it)");
  command->callback([c, &global] {
    check_output_folder(c->out);
    const StartTime start = std::chrono::steady_clock::now();
    // reading, remeshing a proxy (when one is made), the classification's five, writing
    ProgressBar progress(global, 8);
    progress.stage("reading " + c->mesh);
    const BuiltMesh built = read_mesh(c->mesh);
    c->training = read_spots(c->spots);
    classify_mesh(start, built, *c, [&](const std::string& stage) { progress.stage(stage); });
  });
}

}  // namespace reliefseg::cli
