#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/relief/relief_extraction.h"

namespace reliefseg::cli {

namespace {

struct ExtractCommand {
  std::string mesh, spots, contour, out, method = "classify";
  ExtractionOptions options;
  bool svm_search = false;
};

nlohmann::json curves_json(const std::vector<SnakeCurve>& snakes) {
  nlohmann::json curves = nlohmann::json::array();
  for (const SnakeCurve& s : snakes) {
    nlohmann::json points = nlohmann::json::array();
    for (const ClosestPoint& p : s.snaxels) {
      points.push_back({p.position.x(), p.position.y(), p.position.z()});
    }
    curves.push_back({{"closed", s.closed}, {"points", points}});
  }
  return curves;
}

nlohmann::json phase_json(const std::vector<EvolutionReport>& reports) {
  nlohmann::json phases = nlohmann::json::array();
  for (const EvolutionReport& r : reports) {
    phases.push_back(
        {{"iterations", r.iterations}, {"converged", r.converged}, {"moves", r.moves}});
  }
  return phases;
}

nlohmann::json report(const ExtractCommand& c, const SurfaceMesh& mesh, const ReliefExtraction& x,
                      double total) {
  const ReliefClassification& k = x.classification;
  const ReliefBoundary& b = x.boundary;
  nlohmann::json features = nlohmann::json::array();
  for (const FeatureId& id : k.features) features.push_back(id.name());
  nlohmann::json problems = nlohmann::json::array();
  if (x.relief_components != 1) {
    problems.push_back(
        fmt::format("the relief region has {} connected parts, not one", x.relief_components));
  }
  for (std::size_t i = 0; i < b.final_reports.size(); ++i) {
    if (!b.coarse_reports[i].converged || !b.final_reports[i].converged) {
      problems.push_back(fmt::format("contour {} did not converge", i));
    }
  }
  return {{"mesh", c.mesh},
          {"spots", c.spots},
          {"contour", c.contour},
          {"method", c.method},
          {"vertices", mesh.n_vertices()},
          {"relief_vertices", std::count(x.labels.begin(), x.labels.end(), 1)},
          {"relief_components", x.relief_components},
          {"relief_faces", x.cut.relief.mesh.n_faces()},
          {"background_faces", x.cut.background.mesh.n_faces()},
          {"radius", k.radius},
          {"relief_height", b.relief_height},
          {"relief_height_estimated", b.height_estimated},
          {"selection", strategy_name(c.options.classification.strategy)},
          {"features", features},
          {"regions", c.options.classification.regions == RegionFilter::Marked ? "marked" : "all"},
          {"svm", {{"c", k.svm.c}, {"gamma", k.svm.gamma}}},
          {"kappa", {{"training", k.training_kappa}, {"cross_validation", k.cv_kappa}}},
          {"coarse", phase_json(b.coarse_reports)},
          {"optimisation", phase_json(b.final_reports)},
          {"problems", problems},
          {"seconds",
           {{"features", k.seconds.training_features + k.seconds.mesh_features},
            {"selection", k.seconds.selection},
            {"svm", k.seconds.training + k.seconds.prediction},
            {"coarse", b.coarse_seconds},
            {"optimisation", b.optimisation_seconds},
            {"region_and_cut", x.region_seconds},
            {"total", total}}}};
}

void write_outputs(const ExtractCommand& c, const SurfaceMesh& mesh, const ReliefExtraction& x,
                   const nlohmann::json& json) {
  const std::filesystem::path dir = c.out;
  create_output_folder(dir);
  std::vector<Rgb> colours(x.labels.size());
  for (std::size_t i = 0; i < colours.size(); ++i) {
    colours[i] = x.labels[i] ? Rgb{230, 140, 40} : Rgb{170, 170, 170};
  }
  write_labels(dir / "labels.txt", x.labels);
  std::vector<Curve> boundary;
  for (const SnakeCurve& s : x.boundary.final) boundary.push_back(to_curve(s));
  write_curves(dir / "boundary.json", boundary);
  write_mesh(dir / "relief.ply", x.cut.relief.mesh);
  write_mesh(dir / "background.ply", x.cut.background.mesh);
  write_mesh(dir / "segmentation.ply", mesh, {.vertex_colors = colours, .vertex_labels = x.labels});
  write_file_atomically(dir / "snake.json",
                        nlohmann::json{{"coarse", curves_json(x.boundary.coarse)},
                                       {"final", curves_json(x.boundary.final)}}
                                .dump(1) +
                            "\n");
  write_file_atomically(dir / "report.json", json.dump(1) + "\n");
}

}  // namespace

void register_extract(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<ExtractCommand>();
  CLI::App* command = app.add_subcommand(
      "extract",
      "Cut the relief out of a scanned mesh (paper 000 §4): classify the vertices from the "
      "training spots, move the rough contour to the relief's foot (coarse evolution on the "
      "classification, optimisation on integral planarity), cut the mesh along it");
  command->add_option("MESH", c->mesh, "mesh file")->required();
  command->add_option("--spots", c->spots, "training spots (spots.json)")->required();
  command
      ->add_option("--contour", c->contour,
                   "rough initial contour(s) on the background (contour.json)")
      ->required();
  command->add_option("-o,--out", c->out, "output folder")->required();
  command->add_option("--method", c->method, "segmentation approach (classify; smooth comes later)")
      ->check(CLI::IsMember({"classify"}))
      ->capture_default_str();
  command
      ->add_option("--relief-height", c->options.boundary.relief_height,
                   "relief height h (default: estimated from the coarse contour)")
      ->check(CLI::PositiveNumber);
  add_classifier_options(*command, c->options.classification, c->svm_search);
  command->callback([c, &global] {
    const auto start = std::chrono::steady_clock::now();
    ProgressBar progress(global, 9);
    progress.stage("reading " + c->mesh);
    const BuiltMesh built = read_mesh(c->mesh);
    const SpotVertices spots = resolve_spots(built.mesh, read_spots(c->spots));
    const std::vector<Curve> contours = read_curves(c->contour);
    check_curves(built.mesh, contours);
    ExtractionOptions options = c->options;
    options.classification.tuning = c->svm_search ? SvmTuning::GridSearch : SvmTuning::Defaults;
    options.classification.progress = [&](std::string_view s) { progress.stage(std::string(s)); };
    const ReliefExtraction x = extract_relief(built.mesh, spots, contours, options);
    progress.stage("writing " + c->out);
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const nlohmann::json json = report(*c, built.mesh, x, total);
    write_outputs(*c, built.mesh, x, json);
    for (const auto& problem : json["problems"]) spdlog::warn("{}", problem.get<std::string>());
    spdlog::info(
        "relief: {} of {} vertices, {} faces after the cut; h = {:.3g}{}; {:.1f} s; "
        "written to {}",
        std::count(x.labels.begin(), x.labels.end(), 1), x.labels.size(),
        x.cut.relief.mesh.n_faces(), x.boundary.relief_height,
        x.boundary.height_estimated ? " (estimated)" : "", total, c->out);
  });
}

}  // namespace reliefseg::cli
