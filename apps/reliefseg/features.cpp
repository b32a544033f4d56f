#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli.h"
#include "reliefseg/core/annotations.h"
#include "reliefseg/core/npy.h"
#include "reliefseg/texture/texture_features.h"

namespace reliefseg::cli {

namespace {

struct FeaturesOptions {
  std::string mesh, out, spots, features = "all";
  TextureFeatureOptions texture;
};

/// Computes the features and writes the matrix and its sidecar.
void run(const FeaturesOptions& options, const GlobalOptions& global) {
  if (std::filesystem::path(options.out).extension() != ".npy") {
    throw InvalidInput(fmt::format("{}: the output must be a .npy file", options.out));
  }
  check_output_file(options.out);
  TextureFeatureOptions texture = options.texture;
  texture.features = parse_features(options.features);
  ProgressBar progress(global, 3);
  progress.stage("reading " + options.mesh);
  const BuiltMesh built = read_mesh(options.mesh);
  std::optional<std::vector<Vertex>> at;  // the spots' vertices, or every vertex
  if (!options.spots.empty()) {
    const SpotVertices spots = resolve_spots(built.mesh, read_spots(options.spots));
    at = spots.relief;
    at->insert(at->end(), spots.background.begin(), spots.background.end());
  }
  progress.stage("computing features");
  const auto start = std::chrono::steady_clock::now();
  const FeatureMatrix f =
      at ? texture_features(built.mesh, texture, *at) : texture_features(built.mesh, texture);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.stage("writing " + options.out);
  nlohmann::json columns = nlohmann::json::array();
  for (const FeatureId& id : f.features) {
    columns.push_back({{"id", id.index()}, {"name", id.name()}, {"description", id.description()}});
  }
  // Rows for the input file's own vertices (not the copies of split non-manifold ones).
  std::vector<Eigen::Index> kept;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < f.vertices.size(); ++i) {
    if (f.vertices[i].idx() >= built.report.input_vertices) continue;
    kept.push_back(Eigen::Index(i));
    rows.push_back(f.vertices[i].idx());
  }
  const nlohmann::json sidecar = {
      {"mesh", options.mesh},
      {"radius", f.radius},
      {"balls", texture.neighbourhood == Neighbourhood::Geodesic ? "geodesic" : "euclidean"},
      {"bins", texture.bins},
      {"columns", columns},
      {"vertices", rows},
      {"seconds", seconds}};
  write_npy(options.out, f.values(kept, Eigen::all));
  write_file_atomically(std::filesystem::path(options.out).replace_extension(".json"),
                        sidecar.dump(1) + "\n");
  spdlog::info("{} features of {} vertices (r = {:.4g}) in {:.2f} s; written to {}",
               f.features.size(), kept.size(), f.radius, seconds, options.out);
}

}  // namespace

void register_features(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<FeaturesOptions>();
  CLI::App* command = app.add_subcommand(
      "features",
      "Multi-scale texture features (paper 000 §4.1, the 81 of its Table 2) as a float32 "
      ".npy (#vertices by #features) with a JSON sidecar naming the columns");
  command->add_option("MESH", options->mesh, "mesh file")->required();
  command
      ->add_option("-o,--out", options->out, "output .npy; the sidecar is the same name with .json")
      ->required();
  add_texture_options(*command, options->texture);
  command->add_option("--features", options->features, "'all' or ids/names, e.g. F_69,F_99,52")
      ->check([](const std::string& list) {  // a bad list is a usage error (exit 2)
        try {
          parse_features(list);
          return std::string();
        } catch (const InvalidInput& e) {
          return std::string(e.what());
        }
      });
  command->add_option("--vertices", options->spots,
                      "only the vertices of these training spots (spots.json)");
  command->callback([options, &global] { run(*options, global); });
}

}  // namespace reliefseg::cli
