#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>

#include "cli.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/synth/grooved_letters.h"
#include "reliefseg/synth/random_scene.h"
#include "reliefseg/synth/relief_scene.h"
#include "reliefseg/synth/texture_bands.h"

namespace reliefseg::cli {

namespace {

struct SynthOptions {
  std::string scene;
  std::string out;
  bool list = false;
  std::size_t vertices = 60000;
  std::uint64_t seed = 1;
  std::size_t count = 1;
  double noise = 0.02;
  std::optional<double> step_height;
  std::optional<double> wall_slope;
  bool top_detail = false;
};

/// The part-segmentation scenes beside the relief catalogue, and the random relief family.
constexpr const char* kRandom = "random";
constexpr const char* kTextureBands = "texture-bands";
constexpr const char* kGroovedLetters = "grooved-letters";

void print_list() {
  for (const SceneSpec& spec : scene_catalogue()) {
    fmt::print("{:<18} {}\n", spec.name, spec.description);
  }
  fmt::print("{:<18} {}\n", kRandom,
             "a relief scene drawn from the random family by --seed (docs/accuracy.md); --count N "
             "writes N scenes, seeds S to S + N - 1, to DIR/random-S, ...");
  fmt::print("{:<18} {}\n", kTextureBands,
             "three bands of bumps, grooves and knurl on a cylinder, no step between them (for "
             "partition; ground truth per face in gt_faces.seg)");
  fmt::print("{:<18} {}\n", kGroovedLetters,
             "flat letters H, T, L on a grooved plate, no step between them (for partition; "
             "ground truth per face in gt_faces.seg)");
}

/// A part-segmentation scene: mesh.ply coloured by part, gt_faces.seg (a face's part is the one
/// most of its corners are in, else its second corner's), scene.json (`info` and the counts).
void write_part_scene(const SynthOptions& options, const SurfaceMesh& mesh,
                      const std::vector<int>& part, std::span<const Rgb> palette,
                      nlohmann::json info) {
  const std::filesystem::path dir = options.out;
  create_output_folder(dir);
  std::vector<Rgb> colours(part.size());
  for (std::size_t i = 0; i < colours.size(); ++i) colours[i] = palette[part[i]];
  std::vector<int> faces(mesh.n_faces());
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    const int x = part[a.idx()], y = part[b.idx()], z = part[c.idx()];
    faces[f.idx()] = (x == y || x == z) ? x : y;
  }
  write_mesh(dir / "mesh.ply", mesh, {.vertex_colors = colours, .vertex_labels = part});
  write_labels(dir / "gt_faces.seg", faces);
  info["vertices"] = mesh.n_vertices();
  info["faces"] = mesh.n_faces();
  info["seed"] = options.seed;
  info["noise"] = options.noise;
  write_file_atomically(dir / "scene.json", info.dump(2) + "\n");
}

void write_texture_bands(const SynthOptions& options) {
  const TextureBands bands = make_texture_bands(
      {.vertices = options.vertices, .noise = options.noise, .seed = options.seed});
  const Rgb palette[3] = {{230, 140, 40}, {60, 150, 220}, {120, 190, 90}};
  const TextureBandsOptions defaults;
  write_part_scene(options, bands.mesh, bands.band, palette,
                   {{"scene", kTextureBands},
                    {"textures", {"bumps", "grooves", "knurl"}},
                    {"texture_period", defaults.texture_period},
                    {"texture_depth", defaults.texture_depth}});
}

/// Part 0 the grooves, 1-3 the letters H, T, L.
void write_grooved_letters(const SynthOptions& options) {
  const GroovedLetters letters = make_grooved_letters(
      {.vertices = options.vertices, .noise = options.noise, .seed = options.seed});
  const Rgb palette[4] = {{170, 170, 170}, {230, 140, 40}, {60, 150, 220}, {120, 190, 90}};
  const GroovedLettersOptions defaults;
  write_part_scene(options, letters.mesh, letters.letter, palette,
                   {{"scene", kGroovedLetters},
                    {"parts", {"grooves", "H", "T", "L"}},
                    {"groove_period", defaults.groove_period},
                    {"groove_depth", defaults.groove_depth},
                    {"stroke", defaults.stroke}});
}

nlohmann::json input_json(const SceneInput& input) {
  return {{"relief_spots", input.relief_spots},
          {"background_spots", input.background_spots},
          {"spot_radius_periods", input.spot_radius_periods},
          {"contour_offset_h", input.contour_offset_h},
          {"contour_points", input.contour_points},
          {"contour_start", input.contour_start},
          {"clockwise", input.clockwise}};
}

void write_scene(const std::filesystem::path& dir, const SceneSpec& spec,
                 const SceneOptions& options, const ReliefScene& scene, nlohmann::json extra) {
  create_output_folder(dir);
  std::vector<Rgb> colours(scene.labels.size());
  std::vector<int> labels(scene.labels.begin(), scene.labels.end());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    colours[i] = labels[i] ? Rgb{230, 140, 40} : Rgb{170, 170, 170};
  }
  write_mesh(dir / "mesh.ply", scene.mesh, {.vertex_colors = colours, .vertex_labels = labels});
  write_labels(dir / "gt_labels.txt", labels);
  write_curves(dir / "gt_boundary.json", scene.boundary);
  write_curves(dir / "contour.json", scene.contours);
  write_spots(dir / "spots.json", scene.spots);
  nlohmann::json info = {
      {"scene", spec.name},
      {"description", spec.description},
      {"base", to_string(spec.base)},
      {"texture", to_string(spec.texture)},
      {"vertices", scene.mesh.n_vertices()},
      {"faces", scene.mesh.n_faces()},
      {"seed", options.seed},
      {"noise", options.noise},
      {"top", to_string(spec.top)},
      {"mean_edge_length", scene.mean_edge_length},
      {"relief_height", scene.relief_height},
      {"texture_radius", scene.texture_radius},
      {"texture_period", spec.texture_period},
      {"texture_depth", spec.texture_depth},
      {"wall_slope_deg", spec.wall_slope_deg},
      {"relief_vertices", std::count(labels.begin(), labels.end(), 1)},
      {"boundary_curves", scene.boundary.size()},
      {"hole_contours", scene.hole_contours},
      {"input", input_json(spec.input)},
  };
  info.update(extra);
  write_file_atomically(dir / "scene.json", info.dump(2) + "\n");
}

/// Scenes seed, seed + 1, ... of the random family: one in DIR, or each in DIR/random-SEED.
void write_random_scenes(const SynthOptions& options, const GlobalOptions& global,
                         bool vertices_given) {
  ProgressBar progress(global, int(options.count));
  for (std::size_t k = 0; k < options.count; ++k) {
    const std::uint64_t seed = options.seed + k;
    progress.stage(fmt::format("generating random-{}", seed));
    const RandomScene random =
        make_random_scene({.seed = seed, .vertices = vertices_given ? options.vertices : 0});
    const std::filesystem::path dir =
        options.count == 1 ? std::filesystem::path(options.out)
                           : std::filesystem::path(options.out) / fmt::format("random-{}", seed);
    write_scene(dir, random.spec, random.options, random.scene,
                {{"reliefs", random.reliefs},
                 {"texture_angle_deg", random.spec.texture_angle_deg},
                 {"step_to_texture", random.spec.step_height / random.spec.texture_depth}});
    spdlog::info("random-{}: {}; {} on a {}, {} vertices; written to {}/", seed, random.outline,
                 to_string(random.spec.texture), to_string(random.spec.base),
                 random.scene.mesh.n_vertices(), dir.string());
  }
}

}  // namespace

void register_synth(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<SynthOptions>();
  CLI::App* command = app.add_subcommand(
      "synth",
      "Generate a synthetic relief scene with its ground truth (mesh.ply, gt_labels.txt, "
      "gt_boundary.json, spots.json, contour.json, scene.json)");
  command->add_option("SCENE", options->scene, "scene name (see --list)");
  command->add_option("-o,--out", options->out, "output folder (created if missing)");
  command->add_flag("--list", options->list, "list the scenes with a line each, then exit");
  CLI::Option* vertices =
      command->add_option("--vertices", options->vertices,
                          "approximate vertex count (random: drawn, 10k-120k, unless given)");
  vertices->default_val(60000)->check(CLI::Range(std::size_t(1000), std::size_t(50000000)));
  command->add_option("--seed", options->seed, "random seed")
      ->check(finite_number(true))
      ->default_val(1);
  command
      ->add_option("--count", options->count,
                   "random: how many scenes (seeds S, S + 1, ...), each in DIR/random-SEED")
      ->check(CLI::Range(std::size_t(1), std::size_t(100000)));
  CLI::Option* noise =
      command->add_option("--noise", options->noise,
                          "scanner noise along the normal, mm (std. dev.; random: drawn, 0-0.04)");
  noise->default_val(0.02)->check(CLI::Range(0.0, 1.0));
  command
      ->add_option("--step-height", options->step_height,
                   "relief height h in mm (default: the scene's)")
      ->check(CLI::Range(0.05, 20.0));
  command
      ->add_option("--wall-slope", options->wall_slope,
                   "wall steepness in degrees, 90 = vertical (default: the scene's)")
      ->check(CLI::Range(10.0, 89.0));
  command->add_flag("--top-detail", options->top_detail, "engrave ring detail on the relief top");
  command->callback([options, vertices, noise, &global] {
    if (options->list) return print_list();
    if (options->scene.empty() || options->out.empty()) {
      throw CLI::ValidationError("synth", "needs SCENE and -o DIR (or --list)");
    }
    check_output_folder(options->out);
    if (options->scene == kRandom) {
      if (options->step_height || options->wall_slope || options->top_detail ||
          noise->count() > 0) {
        throw CLI::ValidationError("synth random",
                                   "draws h, the wall, the top and the noise itself: "
                                   "--step-height, --wall-slope, --top-detail and --noise are "
                                   "for the named scenes");
      }
      return write_random_scenes(*options, global, vertices->count() > 0);
    }
    if (options->count != 1) throw CLI::ValidationError("--count", "is for `synth random` only");
    if (options->scene == kTextureBands || options->scene == kGroovedLetters) {
      (options->scene == kTextureBands ? write_texture_bands : write_grooved_letters)(*options);
      return spdlog::info("{}: written to {}/", options->scene, options->out);
    }
    SceneSpec spec = find_scene(options->scene);
    if (options->step_height) spec.step_height = *options->step_height;
    if (options->wall_slope) spec.wall_slope_deg = *options->wall_slope;
    if (options->top_detail) spec.top = ReliefTop::Engraved;
    ProgressBar progress(global, 2);
    progress.stage("generating " + spec.name);
    const ReliefScene scene = make_scene(
        spec, {.vertices = options->vertices, .seed = options->seed, .noise = options->noise});
    progress.stage("writing " + options->out);
    write_scene(options->out, spec,
                {.vertices = options->vertices, .seed = options->seed, .noise = options->noise},
                scene, nlohmann::json::object());
    spdlog::info("{}: {} vertices, {} relief, h = {} mm, mean edge {:.3g} mm; written to {}/",
                 spec.name, scene.mesh.n_vertices(),
                 std::count(scene.labels.begin(), scene.labels.end(), 1), scene.relief_height,
                 scene.mean_edge_length, options->out);
  });
}

}  // namespace reliefseg::cli
