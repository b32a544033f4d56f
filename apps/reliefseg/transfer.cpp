#include "reliefseg/reuse/relief_transfer.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/core/npy.h"
#include "reports.h"

namespace reliefseg::cli {

namespace {

struct TransferCommand {
  std::string maps, target, out;
  std::vector<double> at, direction;
  ReliefTransferOptions options;
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
};

/// The height map relief-base wrote into `dir`: heightmap.npy's heights (NaN outside the
/// relief) at heightmap.json's pixel. \throw InvalidInput on a missing or inconsistent file.
HeightMap read_height_map(const std::filesystem::path& dir) {
  const std::filesystem::path json_path = dir / "heightmap.json", npy_path = dir / "heightmap.npy";
  nlohmann::json info;
  try {
    info = nlohmann::json::parse(read_file(json_path));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(fmt::format("{}: not JSON ({})", json_path.string(), e.what()));
  }
  const auto pixel = info.find("pixel");
  if (!info.is_object() || pixel == info.end() || !pixel->is_number() ||
      !(pixel->get<double>() > 0) || !std::isfinite(pixel->get<double>())) {
    throw InvalidInput(
        fmt::format("{}: no positive \"pixel\" (relief-base writes it)", json_path.string()));
  }
  const Eigen::MatrixXd values = read_npy(npy_path);
  HeightMap map;
  map.pixel = pixel->get<double>();
  map.height = int(values.rows()), map.width = int(values.cols());
  map.values.resize(std::size_t(values.size()));
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      const double h = values(j, i);
      if (std::isinf(h)) {
        throw InvalidInput(
            fmt::format("{}: height at row {}, column {} is infinite", npy_path.string(), j, i));
      }
      map.values[std::size_t(j) * std::size_t(map.width) + std::size_t(i)] = float(h);
    }
  }
  return map;
}

void run(const TransferCommand& c, const GlobalOptions& global) {
  check_output_folder(c.out);
  ReliefTransferOptions options = c.options;
  options.at = Vec3(c.at[0], c.at[1], c.at[2]);
  if (!c.direction.empty())
    options.direction = Vec3(c.direction[0], c.direction[1], c.direction[2]);
  const HeightMap map = read_height_map(c.maps);
  const BuiltMesh target = read_mesh(c.target, {.non_manifold = c.non_manifold});
  ProgressBar bar(global, 2);
  bar.stage("placing the relief");
  const ReliefTransfer result = transfer_relief(target.mesh, map, options);
  bar.stage("writing");
  const std::filesystem::path dir(c.out);
  start_output_set(dir, "report.json", [](const std::string& name) {
    return name == "mesh.ply" || name == "labels.txt";
  });
  write_mesh(dir / "mesh.ply", result.mesh);
  std::vector<int> labels(result.labels.begin(), result.labels.end());
  write_labels(dir / "labels.txt", labels);
  const auto relief = std::size_t(std::count(labels.begin(), labels.end(), 1));
  const auto vec = [](const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  nlohmann::json report = {{"height_map", c.maps},
                           {"target", c.target},
                           {"anchor", vec(result.anchor)},
                           {"normal", vec(result.normal)},
                           {"parameters",
                            {{"at", c.at},
                             {"direction", c.direction},
                             {"rotate", options.rotate},
                             {"scale", options.scale},
                             {"height_scale", options.height_scale},
                             {"blend", options.blend},
                             {"sharp_angle", options.sharp_angle}}},
                           {"pixel_on_target", options.scale * map.pixel},
                           {"target_vertices", target.mesh.n_vertices()},
                           {"added_vertices", result.added_vertices},
                           {"vertices", result.mesh.n_vertices()},
                           {"faces", result.mesh.n_faces()},
                           {"relief_vertices", relief},
                           {"distortion", distortion_json(result.distortion)},
                           {"seconds", result.seconds}};
  write_file_atomically(dir / "report.json", report.dump(1) + "\n");
  spdlog::info(
      "relief placed at ({:.4g}, {:.4g}, {:.4g}): {} vertices added, {} under the relief; "
      "written to {}",
      result.anchor.x(), result.anchor.y(), result.anchor.z(), result.added_vertices, relief,
      c.out);
}

}  // namespace

void register_transfer(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<TransferCommand>();
  CLI::App* command = app.add_subcommand(
      "transfer",
      "Places a relief's height map (relief-base's output folder) on another surface: the target "
      "refined under the footprint to the map's pixel and displaced along its normals by the "
      "heights, blended at the foot; mesh.ply (the whole target with the relief), labels.txt "
      "(1 where the relief or its blend moved a vertex), report.json");
  command->add_option("HEIGHTMAP_DIR", c->maps, "relief-base's output folder")->required();
  command->add_option("--onto", c->target, "the target mesh")->required();
  command
      ->add_option("--at", c->at,
                   "X,Y,Z: the relief's centre goes to the target's point nearest this")
      ->delimiter(',')
      ->expected(3)
      ->required();
  command
      ->add_option("--direction", c->direction,
                   "DX,DY,DZ: place the centre where the ray from --at along this first meets "
                   "the target, the relief facing back along it")
      ->delimiter(',')
      ->expected(3);
  command->add_option("--rotate", c->options.rotate, "degrees, counterclockwise seen from outside")
      ->default_val(c->options.rotate);
  command->add_option("--scale", c->options.scale, "the relief's lengths times this")
      ->default_val(c->options.scale)
      ->check(finite_number(false));
  command
      ->add_option("--height-scale", c->options.height_scale,
                   "the heights times this (below 1 flattens, negative engraves)")
      ->default_val(c->options.height_scale);
  command
      ->add_option("--blend", c->options.blend,
                   "model units over which the foot fades out beyond the outline; 0 takes 4 "
                   "pixels")
      ->default_val(c->options.blend)
      ->check(finite_number(true));
  command
      ->add_option("--sharp-angle", c->options.sharp_angle,
                   "degrees: a target edge under the relief sharper than this is refused")
      ->default_val(c->options.sharp_angle)
      ->check(finite_number(false));
  command->add_option("-o,--out", c->out, "output folder (created if missing)")->required();
  add_non_manifold_option(*command, c->non_manifold);
  command->callback([c, &global] { run(*c, global); });
}

}  // namespace reliefseg::cli
