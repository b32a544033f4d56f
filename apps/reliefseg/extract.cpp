#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <set>

#include "cli.h"
#include "commands.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/scan/proxy_extraction.h"
#include "reports.h"

namespace reliefseg::cli {

namespace {

nlohmann::json curves_json(std::span<const Contour> contours) {
  nlohmann::json curves = nlohmann::json::array();
  for (const Contour& c : contours) {
    nlohmann::json points = nlohmann::json::array();
    for (const ClosestPoint& p : c.curve.snaxels) {
      points.push_back({p.position.x(), p.position.y(), p.position.z()});
    }
    curves.push_back({{"closed", c.curve.closed}, {"points", points}});
  }
  return curves;
}

void write_snakes(const std::filesystem::path& dir, const ReliefExtraction& x) {
  nlohmann::json snakes = {{"coarse", curves_json(x.boundary.coarse)},
                           {"on_wall", curves_json(x.boundary.wall.contours)},
                           {"optimised", curves_json(x.boundary.optimised)},
                           {"final", curves_json(x.boundary.final)}};
  if (x.smoothing) snakes["on_smoothed"] = curves_json(x.smoothing->on_smoothed);
  write_file_atomically(dir / "snake.json", snakes.dump(1) + "\n");
}

void write_outputs(const ExtractCommand& c, const BuiltMesh& built, const ScanExtraction& scan,
                   nlohmann::json& json, const StageCallback& stage) {
  const ReliefExtraction& x = scan.relief;
  const SurfaceMesh& mesh = built.mesh;
  const std::filesystem::path dir = c.out;
  static const std::set<std::string> kOutputs{"labels.txt",     "boundary.json",    "relief.ply",
                                              "background.ply", "segmentation.ply", "smoothed.ply",
                                              "snake.json"};
  start_output_set(dir, "report.json", [](const std::string& name) {
    return kOutputs.contains(name) || is_relief_base_output(name);
  });
  if (x.smoothing) write_mesh(dir / "smoothed.ply", x.smoothing->smoothed);
  if (!x.failure) {
    const std::vector<Rgb> colours = relief_colours(x.labels);
    write_labels(dir / "labels.txt", of_input_vertices(std::span(x.labels), built));
    std::vector<Curve> boundary;
    for (const Contour& c : x.boundary.final) boundary.push_back(to_curve(c.curve));
    write_curves(dir / "boundary.json", boundary);
    write_mesh(dir / "relief.ply", x.cut.relief.mesh);
    write_mesh(dir / "background.ply", x.cut.background.mesh);
    write_mesh(dir / "segmentation.ply", mesh,
               {.vertex_colors = colours, .vertex_labels = x.labels});
    if (c.base) {
      // The period measured for the proxy (on the spots, or beside the contours), where the
      // user gave none and one was measured.
      ReliefBaseOptions options = *c.base;
      if (options.texture_period == 0) options.texture_period = scan.proxy.period.period;
      const std::vector<std::uint8_t> labels(x.labels.begin(), x.labels.end());
      json["base"] =
          write_relief_base(dir, mesh, labels, x.cut.relief.mesh, options, c.height_map, stage);
      json["base"]["texture_period"]["measured"] = true;
    }
  }
  write_snakes(dir, x);
  write_file_atomically(dir / "report.json", json.dump(1) + "\n");
}

void add_smoothing_options(CLI::App& command, SmoothedCoarseOptions& options) {
  command
      .add_option("--smooth-iterations", options.smoothing_iterations,
                  "smoothing iterations (default: from the texture radius, 5-40)")
      ->check(finite_number(false));
  command
      .add_option("--smoothing", options.scheme,
                  "smoothing scheme: laplacian (paper 000 eq. 17) or taubin (less shrinkage)")
      ->transform(one_of<SmoothingScheme>())
      ->default_str("laplacian");
}

}  // namespace

CommandResult extract_mesh(StartTime start, const BuiltMesh& built, const ExtractCommand& c,
                           const StageCallback& stage) {
  if (!c.training && c.options.method == ExtractionMethod::Classify) {
    throw InvalidInput("extract --method classify needs --spots (or try --method smooth)");
  }
  ExtractionOptions options = c.options;
  options.boundary.texture_radius = options.classification.texture.radius;
  options.progress = [&](std::string_view s) { stage(std::string(s)); };
  const ScanExtraction scan =
      extract_relief_from_scan(built.mesh, c.training, c.contours, options, c.proxy);
  const ReliefExtraction& x = scan.relief;
  stage("writing " + c.out);
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json json =
      extraction_json(x, c.options, built.mesh.n_vertices(), c.training.has_value());
  json["proxy"] = proxy_json(scan.proxy);
  json["mesh"] = c.mesh;
  json["spots"] = c.spots;
  json["contour"] = c.contour;
  json["seconds"]["total"] = total;
  write_outputs(c, built, scan, json, stage);
  if (x.failure) {
    throw NoResult(fmt::format("{}: no relief written (report in {})", x.failure->message, c.out));
  }
  if (x.fallback) {
    spdlog::warn("smoothing failed ({}); used classification", x.fallback->message);
  }
  for (const auto& problem : json["problems"]) spdlog::warn("{}", problem.get<std::string>());
  spdlog::info(
      "relief ({}): {} of {} vertices, {} faces after the cut; h = {:.3g}{}{}; {:.1f} s; "
      "written to {}",
      name_of(x.method), std::count(x.labels.begin(), x.labels.end(), 1), x.labels.size(),
      x.cut.relief.mesh.n_faces(), x.boundary.relief_height,
      x.boundary.height_estimated ? " (estimated)" : "",
      x.against_normals ? ", standing against the faces' normals (an engraving, or faces "
                          "oriented inwards)"
                        : "",
      total, c.out);
  return {.report = std::move(json), .values = {{"labels", {x.labels.begin(), x.labels.end()}}}};
}

void register_extract(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<ExtractCommand>();
  CLI::App* command = app.add_subcommand(
      "extract",
      "Cut the relief out of a scanned mesh (paper 000 §4, §5): move the rough contour to the "
      "relief's foot and cut the mesh along it. classify: classify the vertices from the "
      "training spots, coarse evolution on the classification, optimisation on integral "
      "planarity (snaxels left at a texture bump's foot moved onto the relief's wall and "
      "optimised again), then a move out to the wall's foot. smooth: smooth the texture away, "
      "find the step on the smoothed mesh, map back, optimise and move out likewise; where its "
      "checks fail, again with 1.5 and then 2.25 times r and its smoothing, unless -r or "
      "--smooth-iterations is given. auto: smooth, and classify if its checks fail or its "
      "region has more or fewer parts than contours round the relief (needs --spots). A failed "
      "smooth or auto run writes report.json saying why and exits with 4");
  command->add_option("MESH", c->mesh, "mesh file")->required();
  command->add_option("--spots", c->spots,
                      "training spots (spots.json); needed by classify, optional for auto");
  command
      ->add_option("--contour", c->contour,
                   "rough initial contour(s) on the background (contour.json)")
      ->required();
  command->add_option("-o,--out", c->out, "output folder")->required();
  command->add_option("--method", c->options.method, "segmentation approach")
      ->transform(one_of<ExtractionMethod>())
      ->default_str("auto");
  command
      ->add_option("--relief-height", c->options.boundary.relief_height,
                   "relief height h (default: estimated from the step across the contour)")
      ->check(finite_number(false));
  command
      ->add_option("--max-foot-shift", c->options.boundary.foot.max_shift,
                   "the farthest the optimised contours move out to the wall's foot, in mean "
                   "edge lengths; 0 = keep them where the optimisation left them")
      ->check(finite_number(true))
      ->capture_default_str();
  command
      ->add_option("--wall-reach", c->options.boundary.optimisation.wall.reach,
                   "how far across the optimised contours, in h, a snaxel at a texture bump's "
                   "foot looks for the relief's wall to move onto; 0 = no such move")
      ->check(finite_number(true))
      ->capture_default_str();
  command->add_flag(
      "!--no-proxy", c->proxy.enabled,
      "extract on the mesh itself even where it is much finer than the texture needs (by "
      "default such a scan is remeshed to a twelfth of the texture period measured on the "
      "background spots, or without spots beside the closed contours, the relief found there "
      "and the mesh cut along it)");
  command->add_flag_callback(
      "--base", [c] { c->base = ReliefBaseOptions{}; },
      "also the base under the relief, its heights and their height map (as relief-base: "
      "base.ply, filled.ply, height.npy, heightmap*; the texture period as measured for the "
      "proxy)");
  add_smoothing_options(*command, c->options.smoothed);
  add_classifier_options(*command, c->options.classification);
  command->callback([c, &global] {
    check_output_folder(c->out);
    const StartTime start = std::chrono::steady_clock::now();
    ProgressBar progress(global, c->base ? 14 : 10);
    progress.stage("reading " + c->mesh);
    const BuiltMesh built = read_mesh(c->mesh);
    if (!c->spots.empty()) c->training = read_spots(c->spots);
    c->contours = read_curves(c->contour);
    extract_mesh(start, built, *c, [&](const std::string& stage) { progress.stage(stage); });
  });
}

}  // namespace reliefseg::cli
