#include "reliefseg/reuse/relief_base.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "commands.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/core/npy.h"
#include "reliefseg/core/png.h"
#include "reliefseg/reuse/height_map.h"
#include "reports.h"

namespace reliefseg::cli {

namespace {

struct ReliefBaseCommand {
  std::string mesh, labels, out;
  ReliefBaseOptions options;
  HeightMapOptions map;
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
};

/// heightmap.png (16 bits, the heights' range over 0-65535, 0 outside), heightmap_mask.png,
/// heightmap_preview.png (the heights lit from the upper left, white outside) and
/// heightmap.npy (float32, NaN outside).
void write_height_map(const std::filesystem::path& dir, const HeightMap& map) {
  const std::size_t n = map.values.size();
  float low = std::numeric_limits<float>::infinity(), high = -low;
  for (float h : map.values) {
    if (!std::isnan(h)) low = std::min(low, h), high = std::max(high, h);
  }
  const double range = high > low ? double(high) - double(low) : 1.0;
  std::vector<std::uint16_t> grey(n, 0);
  std::vector<std::uint8_t> mask(n, 0), preview(n, 255);
  const auto at = [&](int i, int j) {
    i = std::clamp(i, 0, map.width - 1), j = std::clamp(j, 0, map.height - 1);
    return map.values[std::size_t(j) * std::size_t(map.width) + std::size_t(i)];
  };
  const Vec3 light = Vec3(-1, 1, 1.5).normalized();  // x right, y up (the first row is the top)
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(map.width) + std::size_t(i);
      const float h = map.values[k];
      if (std::isnan(h)) continue;
      grey[k] = std::uint16_t(std::lround((double(h) - low) / range * 65535));
      mask[k] = 255;
      // Central differences, one-sided where a neighbour is outside.
      const auto slope = [&](float before, float after) {
        const float b = std::isnan(before) ? h : before, a = std::isnan(after) ? h : after;
        return double(a - b) / (2 * map.pixel);
      };
      const double dx = slope(at(i - 1, j), at(i + 1, j)), dy = slope(at(i, j + 1), at(i, j - 1));
      const double shade = std::max(0.0, Vec3(-dx, -dy, 1).normalized().dot(light));
      preview[k] = std::uint8_t(std::lround(40 + 215 * shade));
    }
  }
  write_png16(dir / "heightmap.png", map.width, map.height, grey);
  write_png8(dir / "heightmap_mask.png", map.width, map.height, 1, mask);
  write_png8(dir / "heightmap_preview.png", map.width, map.height, 1, preview);
  Eigen::MatrixXd values(map.height, map.width);
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) values(j, i) = at(i, j);
  }
  write_npy(dir / "heightmap.npy", values);
  const nlohmann::json info = {
      {"pixel", map.pixel},    {"width", map.width},
      {"height", map.height},  {"png_range", {{"0", low}, {"65535", high}}},
      {"charts", map.charts},  {"distortion", distortion_json(map.distortion)},
      {"seconds", map.seconds}};
  write_file_atomically(dir / "heightmap.json", info.dump(1) + "\n");
}

/// Labels of the input's vertices as 0/1 per mesh vertex (a copy the reader made when it split
/// a vertex takes its original's). \throw InvalidInput on a count or a value that is wrong.
std::vector<std::uint8_t> vertex_labels(const std::string& file, const BuiltMesh& built) {
  const std::vector<int> labels = read_labels(file);
  if (labels.size() != built.report.input_vertices) {
    throw InvalidInput(fmt::format("{}: {} labels for the {} vertices of the mesh", file,
                                   labels.size(), built.report.input_vertices));
  }
  std::vector<std::uint8_t> out(built.mesh.n_vertices());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const int label = labels[built.input_vertex[v]];
    if (label != 0 && label != 1) {
      throw InvalidInput(
          fmt::format("{}: label {} of vertex {} is neither 0 (background) nor 1 "
                      "(relief)",
                      file, label, built.input_vertex[v]));
    }
    out[v] = std::uint8_t(label);
  }
  return out;
}

void run(const ReliefBaseCommand& c, const GlobalOptions& global) {
  check_output_folder(c.out);
  const BuiltMesh built = read_mesh(c.mesh, {.non_manifold = c.non_manifold});
  const std::vector<std::uint8_t> labels = vertex_labels(c.labels, built);
  ProgressBar bar(global, 4);
  const std::filesystem::path dir(c.out);
  start_output_set(dir, "report.json", [](const std::string& name) {
    return name == "relief.ply" || is_relief_base_output(name);
  });
  const BuiltMesh relief = relief_faces(built.mesh, labels);
  write_mesh(dir / "relief.ply", relief.mesh);
  nlohmann::json report = {{"mesh", c.mesh}, {"labels", c.labels}};
  report.update(write_relief_base(dir, built.mesh, labels, relief.mesh, c.options, c.map,
                                  [&bar](const std::string& stage) { bar.stage(stage); }));
  write_file_atomically(dir / "report.json", report.dump(1) + "\n");
  spdlog::info("relief {:.3g} to {:.3g} above its base (texture period {:.3g}{}), written to {}",
               report["height"]["min"].get<double>(), report["height"]["max"].get<double>(),
               report["texture_period"]["value"].get<double>(),
               report["texture_period"]["measured"].get<bool>() ? ", measured" : "", c.out);
}

}  // namespace

bool is_relief_base_output(const std::string& name) {
  return name == "base.ply" || name == "filled.ply" || name == "height.npy" ||
         name.starts_with("heightmap");
}

nlohmann::json write_relief_base(const std::filesystem::path& dir, const SurfaceMesh& mesh,
                                 std::span<const std::uint8_t> labels, const SurfaceMesh& relief,
                                 const ReliefBaseOptions& options, const HeightMapOptions& pixel,
                                 const StageCallback& stage) {
  stage("fitting the base");
  const ReliefBase base = estimate_relief_base(mesh, labels, options);
  stage("the base under the relief");
  const BaseUnder under = base_under(relief, ClosestPointQuery(mesh), base);
  stage("flattening the height map");
  const HeightMap map = make_height_map(under.base, under.height, pixel);
  stage("writing the base");
  SurfaceMesh filled = mesh;
  for (Vertex v : filled.vertices()) filled.position(v) = base.base[v];
  write_mesh(dir / "base.ply", under.base);
  write_mesh(dir / "filled.ply", filled);
  write_npy(dir / "height.npy", Eigen::Map<const Eigen::VectorXd>(
                                    under.height.data(), Eigen::Index(under.height.size())));
  write_height_map(dir, map);
  const auto [low, high] = std::minmax_element(under.height.begin(), under.height.end());
  double mean = 0;
  for (double h : under.height) mean += h;
  mean /= double(under.height.size());
  for (const std::string& problem : base.problems) spdlog::warn("{}", problem);
  return {{"texture_period", {{"value", base.texture_period}, {"measured", base.period_measured}}},
          {"problems", base.problems},
          {"cutoff", base.cutoff},
          {"parameters",
           {{"cutoff_periods", options.cutoff_periods},
            {"margin_periods", options.margin_periods},
            {"reach_cutoffs", options.reach_cutoffs},
            {"fit_edges_per_cutoff", options.fit_edges_per_cutoff}}},
          {"data_vertices", base.data_vertices},
          {"fit_vertices", base.fit_vertices},
          {"background_rms", base.background_rms},
          {"relief", {{"vertices", relief.n_vertices()}, {"faces", relief.n_faces()}}},
          {"height", {{"min", *low}, {"max", *high}, {"mean", mean}}},
          {"seconds", {{"base", base.seconds}, {"height_map", map.seconds}}}};
}

void register_relief_base(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<ReliefBaseCommand>();
  CLI::App* command = app.add_subcommand(
      "relief-base",
      "The surface under a segmented relief, as if neither it nor the background's texture were "
      "there (a thin-plate fit of the background, filled under the relief), the relief's "
      "heights above it and their height map (the base flattened by least squares conformal "
      "maps): relief.ply, base.ply (same connectivity), filled.ply, height.npy, heightmap.png "
      "(16 bits), heightmap_mask.png, heightmap_preview.png, heightmap.npy, heightmap.json, "
      "report.json");
  command->add_option("MESH", c->mesh, "input mesh")->required();
  command
      ->add_option("--labels", c->labels, "one 0/1 per vertex, 1 = relief (extract's labels.txt)")
      ->required();
  command->add_option("-o,--out", c->out, "output folder (created if missing)")->required();
  command
      ->add_option("--texture-period", c->options.texture_period,
                   "the background texture's period in model units; 0 measures it")
      ->default_val(c->options.texture_period)
      ->check(finite_number(true));
  command
      ->add_option("--cutoff-periods", c->options.cutoff_periods,
                   "the fit keeps the base's variations longer than this many periods")
      ->default_val(c->options.cutoff_periods)
      ->check(finite_number(false));
  command
      ->add_option("--margin-periods", c->options.margin_periods,
                   "background this near the relief, in periods, is left out of the fit")
      ->default_val(c->options.margin_periods)
      ->check(finite_number(true));
  command
      ->add_option("--pixel", c->map.pixel,
                   "the height map's pixel in model units; 0 takes the relief's mean edge length")
      ->default_val(c->map.pixel)
      ->check(finite_number(true));
  add_non_manifold_option(*command, c->non_manifold);
  command->callback([c, &global] { run(*c, global); });
}

}  // namespace reliefseg::cli
