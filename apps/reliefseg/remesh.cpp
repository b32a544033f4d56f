#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli.h"
#include "commands.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/parts/fs_hierarchy.h"
#include "reliefseg/parts/fs_quality.h"

namespace reliefseg::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json to_json(const Distribution& d) {
  return {{"min", d.min}, {"p5", d.p5}, {"median", d.median}, {"mean", d.mean}, {"max", d.max}};
}

/// Fraction of input faces whose face on `level` (through the finest level) is also the one
/// their centroid projects onto directly: 1 on the finest level, whose map is that projection.
double map_agreement(const SurfaceMesh& input, const FsLevel& level, bool finest) {
  if (finest) return 1.0;
  const std::vector<Index> direct = closest_faces(input, level.mesh.mesh);
  std::size_t same = 0;
  for (std::size_t f = 0; f < direct.size(); ++f) same += direct[f] == level.face_of_input[f];
  return direct.empty() ? 1.0 : double(same) / double(direct.size());
}

nlohmann::json level_json(const ClosestPointQuery& input, const FsLevel& level, bool finest) {
  const FsMeshQuality q = fs_mesh_quality(input, level.mesh);
  return {{"vertices", level.mesh.mesh.n_vertices()},
          {"faces", level.mesh.mesh.n_faces()},
          {"quality_r6", to_json(q.quality_r6)},
          {"quality_r3", to_json(q.quality_r3)},
          {"edge_length_r6", to_json(q.edge_length_r6)},
          {"mean_edge_length", q.mean_edge_length},
          {"hausdorff", q.hausdorff},
          {"hausdorff_in_edges", q.hausdorff / q.mean_edge_length},
          {"hausdorff_input_to_mesh", q.hausdorff_input_to_mesh},
          {"map_agreement", map_agreement(input.mesh(), level, finest)},
          {"seconds", level.seconds}};
}

/// Ids as one integer per line, each first looked up in `map` when one is given (level faces'
/// input triangles to the input file's faces, input polygons' first triangles to level faces).
void write_ids(const std::filesystem::path& path, const std::vector<Index>& ids,
               const std::vector<Index>& map = {}) {
  std::vector<int> values(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) values[i] = int(map.empty() ? ids[i] : map[ids[i]]);
  write_labels(path, values);
}

}  // namespace

CommandResult remesh_mesh(StartTime start, const BuiltMesh& built, const RemeshCommand& c,
                          const StageCallback& stage) {
  const SurfaceMesh& input = built.mesh;
  const double read_seconds = seconds_since(start);
  check_hierarchy_faces(input.n_faces(), c.remeshing.target_faces, c.hierarchy.levels);
  stage("closest-point tree");
  start = std::chrono::steady_clock::now();
  const ClosestPointQuery tree(input);  // shared by the remeshing, hierarchy and quality
  const double tree_seconds = seconds_since(start);
  FsRemeshingOptions remeshing = c.remeshing;
  remeshing.progress = [&](int round, int rounds) {
    stage(fmt::format("remeshing, round {} of {}", round, rounds));
  };
  const FsRemeshing coarsest = fs_remesh(tree, remeshing);
  stage("finer levels");
  start = std::chrono::steady_clock::now();
  const FsHierarchy hierarchy = fs_hierarchy(tree, coarsest, c.hierarchy);
  const double hierarchy_seconds = seconds_since(start);
  spdlog::info("remeshed to {} faces in {:.2f} s; {} finer levels in {:.2f} s",
               coarsest.mesh.mesh.n_faces(), coarsest.seconds, c.hierarchy.levels,
               hierarchy_seconds);

  stage("quality");
  start = std::chrono::steady_clock::now();
  nlohmann::json levels = nlohmann::json::array();
  for (const FsLevel& level : hierarchy.levels) {
    levels.push_back(level_json(tree, level, &level == &hierarchy.levels.back()));
  }
  const double quality_seconds = seconds_since(start);

  stage("writing " + c.out);
  start = std::chrono::steady_clock::now();
  const std::filesystem::path dir = c.out;
  // levelK.ply, levelK_to_input.txt, input_to_levelK.txt, levelK_parents.txt, for any K.
  start_output_set(dir, "report.json", [](const std::string& name) {
    static const std::regex kLevel(
        R"((level\d+(\.ply|_to_input\.txt|_parents\.txt))|input_to_level\d+\.txt)");
    return std::regex_match(name, kLevel);
  });
  // Input triangles of a polygonal input are named by their polygon.
  std::vector<Index> first_triangle(built.report.input_faces, 0);
  for (std::size_t t = built.input_face.size(); t-- > 0;)
    first_triangle[built.input_face[t]] = Index(t);
  for (std::size_t l = 0; l < hierarchy.levels.size(); ++l) {
    const FsLevel& level = hierarchy.levels[l];
    write_mesh(dir / fmt::format("level{}.ply", l), level.mesh.mesh);
    write_ids(dir / fmt::format("level{}_to_input.txt", l), level.input_face, built.input_face);
    write_ids(dir / fmt::format("input_to_level{}.txt", l), first_triangle, level.face_of_input);
    if (l > 0) write_ids(dir / fmt::format("level{}_parents.txt", l), level.parent);
  }
  nlohmann::json report = {
      {"mesh", c.mesh},
      {"input", {{"vertices", input.n_vertices()}, {"faces", built.report.input_faces}}},
      {"parameters",
       {{"target_faces", c.remeshing.target_faces},
        {"levels", c.hierarchy.levels},
        {"sensitivity", c.remeshing.embedding.sensitivity},
        {"normals", name_of(coarsest.embedding.estimate)},
        {"iterations", c.remeshing.iterations},
        {"relaxation_sweeps", c.hierarchy.relaxation_sweeps}}},
      {"target_length_r6", coarsest.target_length},
      {"levels", levels},
      {"seconds",
       {{"read", read_seconds},
        {"closest_point_tree", tree_seconds},
        {"remesh", coarsest.seconds},
        {"hierarchy", hierarchy_seconds},
        {"quality", quality_seconds},
        {"write", seconds_since(start)}}}};
  if (coarsest.embedding.estimate == FsNormals::Patch) {
    report["parameters"]["patch_radius"] = coarsest.embedding.patch_radius;
  }
  write_file_atomically(dir / "report.json", report.dump(1) + "\n");
  spdlog::info("wrote {} levels to {}", hierarchy.levels.size(), c.out);
  return {.report = report};
}

void register_remesh(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<RemeshCommand>();
  CLI::App* command = app.add_subcommand(
      "remesh",
      "Feature-sensitive isotropic remeshing and its hierarchy (paper 001 §3-4): levelK.ply, "
      "the face maps between levels and to the input, report.json");
  command->add_option("MESH", c->mesh, "input mesh")->required();
  command->add_option("-o,--out", c->out, "output folder (created if missing)")->required();
  command->add_option("--faces", c->remeshing.target_faces, "triangles of the coarsest level")
      ->required()
      ->check(CLI::Range(kMinTargetFaces, std::size_t(50'000'000)));
  command->add_option("--levels", c->hierarchy.levels, "finer levels, each 4x the faces")
      ->default_val(0)
      ->check(CLI::Range(0, 5));
  command
      ->add_option("-w,--sensitivity", c->remeshing.embedding.sensitivity,
                   "feature sensitivity w, on the model scaled to a unit box (paper: 0.03-0.1)")
      ->default_val(c->remeshing.embedding.sensitivity)
      ->check(finite_number(true))
      ->check(CLI::Range(0.0, 1.0));
  command
      ->add_option("--normals", c->remeshing.embedding.normals,
                   "normal estimate: one-ring, quadric (a 2-ring fit, for noisy scans), patch (the "
                   "mean over half an edge asked for, for fine scans), or auto (patch for an "
                   "input of at least 16 times --faces triangles, else one-ring)")
      ->transform(one_of<FsNormals>())
      ->default_str("auto");
  command->add_option("--iterations", c->remeshing.iterations, "remeshing rounds")
      ->default_val(c->remeshing.iterations)
      ->check(CLI::Range(1, 100));
  command
      ->add_option("--relaxation-sweeps", c->hierarchy.relaxation_sweeps,
                   "spring-energy steps per finer level")
      ->default_val(c->hierarchy.relaxation_sweeps)
      ->check(CLI::Range(0, 100));
  add_non_manifold_option(*command, c->non_manifold);
  command->callback([c, &global] {
    check_output_folder(c->out);
    const StartTime start = std::chrono::steady_clock::now();
    const BuiltMesh built = read_mesh(c->mesh, {.non_manifold = c->non_manifold});
    spdlog::info("{}: {} vertices, {} faces", c->mesh, built.mesh.n_vertices(),
                 built.mesh.n_faces());
    ProgressBar bar(global, c->remeshing.iterations + 4);
    remesh_mesh(start, built, *c, [&bar](const std::string& stage) { bar.stage(stage); });
  });
}

}  // namespace reliefseg::cli
