#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "reports.h"

namespace reliefseg::cli {

namespace {

struct InfoOptions {
  std::string mesh;
  bool json = false;
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
};

void print_text(const nlohmann::json& j) {
  auto row = [](const char* name, const std::string& value) {
    fmt::print("  {:<22} {}\n", name, value);
  };
  fmt::print("{}\n", j["file"].get<std::string>());
  row("vertices", fmt::format("{}", j["vertices"].get<std::size_t>()));
  row("faces", fmt::format("{}", j["faces"].get<std::size_t>()));
  row("edges", fmt::format("{}", j["edges"].get<std::size_t>()));
  row("components", fmt::format("{}", j["components"].get<std::size_t>()));
  row("boundary loops", fmt::format("{}", j["boundary_loops"].get<std::size_t>()));
  row("genus", fmt::format("{} (Euler characteristic {})", j["genus"].get<long>(),
                           j["euler_characteristic"].get<long>()));
  row("mean edge length", fmt::format("{:.6g}", j["mean_edge_length"].get<double>()));
  if (j.contains("bounding_box")) {
    const auto& box = j["bounding_box"];
    auto p = [](const nlohmann::json& v) {
      return fmt::format("({:.6g}, {:.6g}, {:.6g})", v[0].get<double>(), v[1].get<double>(),
                         v[2].get<double>());
    };
    row("bounding box", fmt::format("{} .. {}, diagonal {:.6g}", p(box["min"]), p(box["max"]),
                                    box["diagonal"].get<double>()));
  }
  if (j["manifold"].get<bool>()) {
    row("manifold", "yes");
  } else {
    row("manifold", fmt::format("no: {} non-manifold edges, {} inconsistently oriented edges and "
                                "{} non-manifold vertices split ({} vertices added)",
                                j["non_manifold_edges"].get<std::size_t>(),
                                j["inconsistent_edges"].get<std::size_t>(),
                                j["non_manifold_vertices"].get<std::size_t>(),
                                j["added_vertices"].get<std::size_t>()));
  }
  row("degenerate faces", fmt::format("{}", j["degenerate_faces"].get<std::size_t>()));
  row("isolated vertices", fmt::format("{}", j["isolated_vertices"].get<std::size_t>()));
  const auto& input = j["input"];
  if (input["triangulated_polygons"].get<std::size_t>() > 0) {
    row("polygons triangulated",
        fmt::format("{}", input["triangulated_polygons"].get<std::size_t>()));
  }
  if (input["welded_corners"].get<std::size_t>() > 0) {
    row("STL corners welded", fmt::format("{}", input["welded_corners"].get<std::size_t>()));
  }
}

}  // namespace

void register_info(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = app.add_subcommand(
      "info",
      "Counts, components, boundary loops, edge length, bounding box and the validation "
      "report (non-manifold, degenerate, isolated) of a mesh");
  command->add_option("MESH", options->mesh, "mesh file (.off, .obj, .ply, .stl)")->required();
  command->add_flag("--json", options->json, "print machine-readable JSON instead of text");
  add_non_manifold_option(*command, options->non_manifold);
  command->callback([options, &global] {
    ProgressBar progress(global, 2);
    progress.stage("reading " + options->mesh);
    const BuiltMesh built = read_mesh(options->mesh, {.non_manifold = options->non_manifold});
    progress.stage("analysing");
    nlohmann::json j = mesh_json(built);
    j["file"] = options->mesh;
    if (options->json) {
      fmt::print("{}\n", j.dump(2));
    } else {
      print_text(j);
    }
  });
}

}  // namespace reliefseg::cli
