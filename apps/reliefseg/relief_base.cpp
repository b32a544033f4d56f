#include "reliefseg/relief/relief_base.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/core/npy.h"

namespace reliefseg::cli {

namespace {

struct ReliefBaseCommand {
  std::string mesh, labels, out;
  ReliefBaseOptions options;
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
};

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
  ProgressBar bar(global, 3);
  bar.stage("fitting the base");
  const ReliefBase base = estimate_relief_base(built.mesh, labels, c.options);
  bar.stage("cutting the relief out");
  const ReliefPiece piece = relief_piece(built.mesh, labels, base);
  bar.stage("writing");
  const std::filesystem::path dir(c.out);
  start_output_set(dir, "report.json", [](const std::string& name) {
    return name == "relief.ply" || name == "base.ply" || name == "filled.ply" ||
           name == "height.npy";
  });
  SurfaceMesh filled = built.mesh;
  for (Vertex v : filled.vertices()) filled.position(v) = base.base[v];
  write_mesh(dir / "relief.ply", piece.relief.mesh);
  write_mesh(dir / "base.ply", piece.base);
  write_mesh(dir / "filled.ply", filled);
  write_npy(dir / "height.npy", Eigen::Map<const Eigen::VectorXd>(
                                    piece.height.data(), Eigen::Index(piece.height.size())));
  const auto [low, high] = std::minmax_element(piece.height.begin(), piece.height.end());
  double mean = 0;
  for (double h : piece.height) mean += h;
  mean /= double(piece.height.size());
  const nlohmann::json report = {
      {"mesh", c.mesh},
      {"labels", c.labels},
      {"texture_period", {{"value", base.texture_period}, {"measured", base.period_measured}}},
      {"cutoff", base.cutoff},
      {"parameters",
       {{"cutoff_periods", c.options.cutoff_periods},
        {"margin_periods", c.options.margin_periods}}},
      {"data_vertices", base.data_vertices},
      {"background_rms", base.background_rms},
      {"relief",
       {{"vertices", piece.relief.mesh.n_vertices()}, {"faces", piece.relief.mesh.n_faces()}}},
      {"height", {{"min", *low}, {"max", *high}, {"mean", mean}}},
      {"seconds", base.seconds}};
  write_file_atomically(dir / "report.json", report.dump(1) + "\n");
  spdlog::info("relief {:.3g} to {:.3g} above its base (texture period {:.3g}{}), written to {}",
               *low, *high, base.texture_period, base.period_measured ? ", measured" : "", c.out);
}

}  // namespace

void register_relief_base(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<ReliefBaseCommand>();
  CLI::App* command = app.add_subcommand(
      "relief-base",
      "The surface under a segmented relief, as if neither it nor the background's texture were "
      "there (a thin-plate fit of the background, filled under the relief), and the relief's "
      "heights above it: relief.ply, base.ply (same connectivity), filled.ply, height.npy, "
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
  add_non_manifold_option(*command, c->non_manifold);
  command->callback([c, &global] { run(*c, global); });
}

}  // namespace reliefseg::cli
