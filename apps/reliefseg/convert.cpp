#include <spdlog/spdlog.h>

#include "cli.h"

namespace reliefseg::cli {

namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
  bool weld = false;
};

}  // namespace

void register_convert(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* command = app.add_subcommand(
      "convert",
      "Convert a mesh between formats (read: off obj ply stl; write: ply off obj), "
      "validating and repairing it on the way");
  command->add_option("IN", options->input, "input mesh")->required();
  command->add_option("OUT", options->output, "output mesh; the extension picks the format")
      ->required();
  add_non_manifold_option(*command, options->non_manifold);
  command->add_flag("--weld", options->weld,
                    "merge vertices at exactly the same position (a triangle soup's corners)");
  command->callback([options, &global] {
    format_from_path(options->output);  // refuse an unknown output format before reading
    check_output_file(options->output);
    ProgressBar progress(global, 2);
    progress.stage("reading " + options->input);
    const BuiltMesh built =
        read_mesh(options->input, {.non_manifold = options->non_manifold, .weld = options->weld});
    const MeshReport& report = built.report;
    if (options->weld) spdlog::info("welded {} corners", report.welded_corners);
    if (report.added_vertices > 0) {
      spdlog::warn("split {} non-manifold vertices: {} vertices added after the input's",
                   report.non_manifold_vertices, report.added_vertices);
    }
    if (report.triangulated_polygons > 0) {
      spdlog::info("triangulated {} polygons", report.triangulated_polygons);
    }
    progress.stage("writing " + options->output);
    write_mesh(options->output, built.mesh);
    spdlog::info("wrote {} ({} vertices, {} faces)", options->output, built.mesh.n_vertices(),
                 built.mesh.n_faces());
  });
}

}  // namespace reliefseg::cli
