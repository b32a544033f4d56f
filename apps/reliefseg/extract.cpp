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
  std::string mesh, spots, contour, out;
  ExtractionOptions options;
  bool svm_search = false;
  double relief_height = 0;
  double max_foot_shift = FootOptions{}.max_shift;
  double wall_reach = WallOptions{}.reach;
};

std::string method_name(ExtractionMethod method) {
  switch (method) {
    case ExtractionMethod::Classify:
      return "classify";
    case ExtractionMethod::Smooth:
      return "smooth";
    case ExtractionMethod::Auto:
      return "auto";
  }
  return "";
}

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
    phases.push_back({{"iterations", r.iterations},
                      {"converged", r.converged},
                      {"moves", r.moves},
                      {"seconds", r.seconds}});
  }
  return phases;
}

nlohmann::json classification_json(const ExtractCommand& c, const ReliefClassification& k) {
  nlohmann::json features = nlohmann::json::array();
  for (const FeatureId& id : k.features) features.push_back(id.name());
  return {{"radius", k.radius},
          {"selection", strategy_name(c.options.classification.strategy)},
          {"features", features},
          {"regions", c.options.classification.regions == RegionFilter::Marked ? "marked" : "all"},
          {"region_gap", c.options.classification.region_gap},
          {"svm", {{"c", k.svm.c}, {"gamma", k.svm.gamma}}},
          {"kappa", {{"training", k.training_kappa}, {"cross_validation", k.cv_kappa}}},
          {"seconds",
           {{"features", k.seconds.training_features + k.seconds.mesh_features},
            {"selection", k.seconds.selection},
            {"svm", k.seconds.training + k.seconds.prediction}}}};
}

nlohmann::json smoothing_json(const ExtractCommand& c, const SmoothedBoundary& s) {
  return {
      {"scheme", c.options.smoothing.scheme == SmoothingScheme::Laplacian ? "laplacian" : "taubin"},
      {"iterations", s.smoothing_iterations},
      {"step_support", s.step_support},
      {"step_height", s.step.height},
      {"texture_height", s.step.texture},
      {"smoothed_phase", phase_json(s.boundary.coarse_reports)},
      {"failure", s.failure},
      {"seconds", {{"smoothing", s.smoothing_seconds}}}};
}

nlohmann::json report(const ExtractCommand& c, const SurfaceMesh& mesh, const ReliefExtraction& x,
                      double total) {
  const ReliefBoundary& b = x.boundary;
  nlohmann::json problems = nlohmann::json::array();
  if (x.failure.empty() && x.relief_components != x.expected_components) {
    problems.push_back(fmt::format("the relief region has {} connected parts, {} expected",
                                   x.relief_components, x.expected_components));
  }
  for (std::size_t i = 0; i < b.final_reports.size(); ++i) {
    if (!b.coarse_reports[i].converged || !b.final_reports[i].converged) {
      problems.push_back(fmt::format("contour {} did not converge", i));
    }
  }
  nlohmann::json json = {{"mesh", c.mesh},
                         {"spots", c.spots},
                         {"contour", c.contour},
                         {"method_requested", method_name(c.options.method)},
                         {"method", x.failure.empty() ? method_name(x.method) : "none"},
                         {"vertices", mesh.n_vertices()},
                         {"relief_height", b.relief_height},
                         {"relief_height_estimated", b.height_estimated},
                         {"coarse", phase_json(b.coarse_reports)},
                         {"optimisation", phase_json(b.final_reports)},
                         {"foot",
                          {{"max_shift", c.max_foot_shift},
                           {"shift", b.foot.shift},
                           {"onset", b.foot.onset},
                           {"profile_bins", b.foot.profile_bins}}},
                         {"wall",
                          {{"reach", c.wall_reach},
                           {"snaxels", b.wall.snaxels},
                           {"off_wall", b.wall.off_wall},
                           {"moved", b.wall.moved}}},
                         {"problems", problems},
                         {"seconds",
                          {{"coarse", b.coarse_seconds},
                           {"optimisation", b.optimisation_seconds},
                           {"region_and_cut", x.region_seconds},
                           {"total", total}}}};
  if (!x.failure.empty()) json["failure"] = x.failure;
  if (!x.fallback.empty()) json["fallback"] = x.fallback;
  if (x.failure.empty()) {
    json["relief_vertices"] = std::count(x.labels.begin(), x.labels.end(), 1);
    json["relief_components"] = x.relief_components;
    json["speck_vertices"] = x.speck_vertices;
    json["relief_faces"] = x.cut.relief.mesh.n_faces();
    json["background_faces"] = x.cut.background.mesh.n_faces();
  }
  if (x.classification) json["classification"] = classification_json(c, *x.classification);
  if (x.smoothing) json["smoothing"] = smoothing_json(c, *x.smoothing);
  return json;
}

void write_snakes(const std::filesystem::path& dir, const ReliefExtraction& x) {
  nlohmann::json snakes = {{"coarse", curves_json(x.boundary.coarse)},
                           {"on_wall", curves_json(x.boundary.wall.curves)},
                           {"optimised", curves_json(x.boundary.optimised)},
                           {"final", curves_json(x.boundary.final)}};
  if (x.smoothing) snakes["on_smoothed"] = curves_json(x.smoothing->on_smoothed);
  write_file_atomically(dir / "snake.json", snakes.dump(1) + "\n");
}

void write_outputs(const ExtractCommand& c, const BuiltMesh& built, const ReliefExtraction& x,
                   const nlohmann::json& json) {
  const SurfaceMesh& mesh = built.mesh;
  const std::filesystem::path dir = c.out;
  create_output_folder(dir);
  if (x.smoothing) write_mesh(dir / "smoothed.ply", x.smoothing->smoothed);
  if (x.failure.empty()) {
    std::vector<Rgb> colours(x.labels.size());
    for (std::size_t i = 0; i < colours.size(); ++i) {
      colours[i] = x.labels[i] ? Rgb{230, 140, 40} : Rgb{170, 170, 170};
    }
    write_labels(dir / "labels.txt", of_input_vertices(std::span(x.labels), built));
    std::vector<Curve> boundary;
    for (const SnakeCurve& s : x.boundary.final) boundary.push_back(to_curve(s));
    write_curves(dir / "boundary.json", boundary);
    write_mesh(dir / "relief.ply", x.cut.relief.mesh);
    write_mesh(dir / "background.ply", x.cut.background.mesh);
    write_mesh(dir / "segmentation.ply", mesh,
               {.vertex_colors = colours, .vertex_labels = x.labels});
  }
  write_snakes(dir, x);
  write_file_atomically(dir / "report.json", json.dump(1) + "\n");
}

void add_smoothing_options(CLI::App& command, SmoothedBoundaryOptions& options) {
  command
      .add_option("--smooth-iterations", options.smoothing_iterations,
                  "smoothing iterations (default: from the texture radius, 5-40)")
      ->check(finite_number(false));
  command
      .add_option("--smoothing", options.scheme,
                  "smoothing scheme: laplacian (paper 000 eq. 17) or taubin (less shrinkage)")
      ->transform(one_of(std::map<std::string, SmoothingScheme>{
          {"laplacian", SmoothingScheme::Laplacian}, {"taubin", SmoothingScheme::Taubin}}))
      ->default_str("laplacian");
}

}  // namespace

void register_extract(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<ExtractCommand>();
  CLI::App* command = app.add_subcommand(
      "extract",
      "Cut the relief out of a scanned mesh (paper 000 §4, §5): move the rough contour to the "
      "relief's foot and cut the mesh along it. classify: classify the vertices from the "
      "training spots, coarse evolution on the classification, optimisation on integral "
      "planarity (snaxels left at a texture bump's foot moved onto the relief's wall and "
      "optimised again), then a move out to the wall's foot. smooth: smooth the texture away, find "
      "the step on the smoothed mesh, map back, optimise and move out likewise. auto: smooth, and "
      "classify if its checks fail or its region has more "
      "parts than contours round the relief (needs --spots). A "
      "failed smooth or auto run writes report.json saying why and exits with 4");
  command->add_option("MESH", c->mesh, "mesh file")->required();
  command->add_option("--spots", c->spots,
                      "training spots (spots.json); needed by classify, optional for auto");
  command
      ->add_option("--contour", c->contour,
                   "rough initial contour(s) on the background (contour.json)")
      ->required();
  command->add_option("-o,--out", c->out, "output folder")->required();
  command->add_option("--method", c->options.method, "segmentation approach")
      ->transform(
          one_of(std::map<std::string, ExtractionMethod>{{"classify", ExtractionMethod::Classify},
                                                         {"smooth", ExtractionMethod::Smooth},
                                                         {"auto", ExtractionMethod::Auto}}))
      ->default_str("auto");
  command
      ->add_option("--relief-height", c->relief_height,
                   "relief height h (default: estimated from the step across the contour)")
      ->check(finite_number(false));
  command
      ->add_option("--max-foot-shift", c->max_foot_shift,
                   "the farthest the optimised contours move out to the wall's foot, in mean "
                   "edge lengths; 0 = keep them where the optimisation left them")
      ->check(finite_number(true))
      ->capture_default_str();
  command
      ->add_option("--wall-reach", c->wall_reach,
                   "how far across the optimised contours, in h, a snaxel at a texture bump's "
                   "foot looks for the relief's wall to move onto; 0 = no such move")
      ->check(finite_number(true))
      ->capture_default_str();
  add_smoothing_options(*command, c->options.smoothing);
  add_classifier_options(*command, c->options.classification, c->svm_search);
  command->callback([c, &global] {
    const auto start = std::chrono::steady_clock::now();
    ProgressBar progress(global, 9);
    progress.stage("reading " + c->mesh);
    const BuiltMesh built = read_mesh(c->mesh);
    if (c->spots.empty() && c->options.method == ExtractionMethod::Classify) {
      throw InvalidInput("extract --method classify needs --spots (or try --method smooth)");
    }
    std::optional<SpotVertices> spots;
    if (!c->spots.empty()) spots = resolve_spots(built.mesh, read_spots(c->spots));
    const std::vector<Curve> contours = read_curves(c->contour);
    check_curves(ClosestPointQuery(built.mesh), contours);
    ExtractionOptions options = c->options;
    options.boundary.relief_height = options.smoothing.relief_height = c->relief_height;
    options.boundary.foot.max_shift = options.smoothing.foot.max_shift = c->max_foot_shift;
    options.boundary.optimisation.wall.reach = options.smoothing.optimisation.wall.reach =
        c->wall_reach;
    options.smoothing.texture_radius = options.classification.texture.radius;
    options.classification.tuning = c->svm_search ? SvmTuning::GridSearch : SvmTuning::Defaults;
    options.classification.progress = [&](std::string_view s) { progress.stage(std::string(s)); };
    const ReliefExtraction x = extract_relief(built.mesh, spots, contours, options);
    progress.stage("writing " + c->out);
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const nlohmann::json json = report(*c, built.mesh, x, total);
    write_outputs(*c, built, x, json);
    if (!x.failure.empty()) {
      throw NoResult(fmt::format("{}: no relief written (report in {})", x.failure, c->out));
    }
    if (!x.fallback.empty()) spdlog::warn("smoothing failed ({}); used classification", x.fallback);
    for (const auto& problem : json["problems"]) spdlog::warn("{}", problem.get<std::string>());
    spdlog::info(
        "relief ({}): {} of {} vertices, {} faces after the cut; h = {:.3g}{}; {:.1f} s; "
        "written to {}",
        method_name(x.method), std::count(x.labels.begin(), x.labels.end(), 1), x.labels.size(),
        x.cut.relief.mesh.n_faces(), x.boundary.relief_height,
        x.boundary.height_estimated ? " (estimated)" : "", total, c->out);
  });
}

}  // namespace reliefseg::cli
