#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "commands.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/parts/partition.h"

namespace reliefseg::cli {

namespace {

/// Distinct colours for region ids (hues a golden angle apart).
Rgb region_colour(int id) {
  const double h = std::fmod(id * 137.508, 360.0) / 60.0, s = 0.65, v = 0.9;
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (int(h)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  const auto byte = [m](double t) { return std::uint8_t(std::lround(255 * (t + m))); };
  return {byte(r), byte(g), byte(b)};
}

/// The process's peak resident memory so far, in MiB.
double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

/// How a region's automatic k was chosen: each candidate k's drop, the distance of seed k + 1
/// to the seeds before it over seed k's (the largest drop is the lowest ratio).
nlohmann::json automatic_k_json(const PartRegion& region) {
  nlohmann::json drops = nlohmann::json::object();
  const std::vector<double>& d = region.seed_distances;
  for (std::size_t k = 2; k < d.size(); ++k) drops[std::to_string(k)] = d[k] / d[k - 1];
  return {{"chosen", region.children.size()}, {"seed_distance_ratio", drops}};
}

nlohmann::json hierarchy_json(const PartitionResult& r) {
  nlohmann::json regions = nlohmann::json::array();
  for (std::size_t i = 0; i < r.regions.size(); ++i) {
    const PartRegion& region = r.regions[i];
    nlohmann::json node = {
        {"id", i},
        {"parent", region.parent < 0 ? nlohmann::json() : nlohmann::json(region.parent)},
        {"depth", region.depth},
        {"fs_faces", region.fs_faces},
        {"children", region.children}};
    if (region.segmented_on >= 0) node["segmented_on_fs_level"] = region.segmented_on;
    if (!region.seed_distances.empty()) node["automatic_k"] = automatic_k_json(region);
    if (region.label >= 0) {
      node["label"] = region.label;
      node["input_faces"] = region.input_faces;
    }
    regions.push_back(node);
  }
  return {{"fs_level_faces", r.fs_level_faces}, {"regions", regions}};
}

/// report.json: the input, every parameter, the parts, the distance terms, the smoothing's
/// counts, seconds per stage and the peak memory.
nlohmann::json report_json(const PartitionCommand& c, const BuiltMesh& built,
                           const PartitionResult& r, std::size_t parts,
                           const nlohmann::json& problems, const nlohmann::json& terms,
                           std::chrono::steady_clock::time_point start) {
  const SurfaceMesh& input = built.mesh;
  const TriangleDistanceOptions& d = c.options.distance;
  return {{"mesh", c.mesh},
          {"input", {{"vertices", input.n_vertices()}, {"faces", built.report.input_faces}}},
          {"parameters",
           {{"k", c.options.k == 0 ? nlohmann::json("auto") : nlohmann::json(c.options.k)},
            {"max_k", c.options.kmeans.max_k},
            {"levels", c.options.levels},
            {"coarse_faces", c.options.coarse_faces},
            {"max_region_faces", c.options.max_region_faces},
            {"sensitivity", c.options.embedding.sensitivity},
            {"weights",
             {{"c1", d.geodesic_weight},
              {"c2", d.curvature_weight},
              {"texture", 1 - d.geodesic_weight - d.curvature_weight}}},
            {"convex_weight", d.convex_weight},
            {"sigmoid_threshold", d.sigmoid_threshold},
            {"distortion_rings", d.distortion.rings},
            {"texture_radius", d.texture_radius},
            {"texture_samples", name_of(c.options.texture_sampling)},
            {"texture_floor", d.texture_floor},
            {"seed", c.options.kmeans.seed},
            {"probes", c.options.kmeans.probes},
            {"smoothing_rounds", c.options.smoothing.rounds},
            {"band_rings", r.band_rings},
            {"bending_weight", c.options.smoothing.bending_weight}}},
          {"parts", parts},
          {"automatic_k", r.regions.empty() || r.regions[0].seed_distances.empty()
                              ? nlohmann::json()
                              : automatic_k_json(r.regions[0])},
          {"problems", problems},
          {"mean_distance_terms", terms},
          {"smoothing",
           {{"segments", r.smoothing.segments},
            {"branching_vertices", r.smoothing.branching_vertices},
            {"faces_changed", r.smoothing.faces_changed},
            {"island_faces", r.smoothing.island_faces}}},
          {"seconds",
           {{"remeshing", r.seconds.remeshing},
            {"distances", r.seconds.distances},
            {"clustering", r.seconds.clustering},
            {"mapping", r.seconds.mapping},
            {"smoothing", r.seconds.smoothing},
            {"partition", r.seconds.total},
            {"total",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}}},
          {"peak_memory_mib", peak_memory_mib()}};
}

}  // namespace

void resolve_partition_options(PartitionCommand& c) {
  if (c.k > 0 && c.auto_k) throw CLI::ValidationError("partition", "give -k or --auto-k, not both");
  if (!c.weights.empty()) {
    if (c.weights.size() != 2 || !(c.weights[0] >= 0) || !(c.weights[1] >= 0) ||
        !(c.weights[0] + c.weights[1] <= 1)) {
      throw CLI::ValidationError("--weights", "needs c1,c2 >= 0 with c1 + c2 <= 1");
    }
    c.options.distance.geodesic_weight = c.weights[0];
    c.options.distance.curvature_weight = c.weights[1];
  }
  c.options.k = c.k;
}

CommandResult partition_mesh(StartTime start, const BuiltMesh& built, const PartitionCommand& c,
                             const StageCallback& stage) {
  const SurfaceMesh& input = built.mesh;
  if (c.options.k > c.options.coarse_faces) {
    throw InvalidInput(fmt::format("-k {} is more regions than the coarsest level's {} faces",
                                   c.options.k, c.options.coarse_faces));
  }
  PartitionOptions options = c.options;
  options.progress = [&](std::string_view name) { stage(std::string(name)); };
  const PartitionResult r = partition(input, options);
  spdlog::info("partitioned in {:.2f} s", r.seconds.total);
  const std::filesystem::path dir = c.out;
  start_output_set(dir, "report.json", [](const std::string& name) {
    return name == "faces.seg" || name == "segmentation.ply" || name == "hierarchy.json";
  });
  // One id per input face: a polygon takes its first triangle's.
  std::vector<int> per_input(built.report.input_faces, 0);
  for (std::size_t t = built.input_face.size(); t-- > 0;)
    per_input[built.input_face[t]] = r.labels[t];
  std::vector<Rgb> colours(r.labels.size());
  for (std::size_t f = 0; f < colours.size(); ++f) colours[f] = region_colour(r.labels[f]);
  write_labels(dir / "faces.seg", per_input);
  write_mesh(dir / "segmentation.ply", input, {.face_colors = colours, .face_labels = r.labels});
  write_file_atomically(dir / "hierarchy.json", hierarchy_json(r).dump(1) + "\n");
  // Parts are the leaves holding input faces: on an input coarser than the FS mesh a leaf's
  // triangles can cover none.
  std::size_t parts = 0;
  for (const PartRegion& region : r.regions) parts += region.label >= 0 && region.input_faces > 0;
  nlohmann::json problems = nlohmann::json::array();
  if (c.options.levels == 1 && c.options.k > 0 && parts < std::size_t(c.options.k)) {
    problems.push_back(fmt::format(
        "{} parts hold input faces, of the {} asked for: the others were too small to keep "
        "any through the mapping to the input and the boundary smoothing",
        parts, c.options.k));
  }
  for (const auto& problem : problems) spdlog::warn("{}", problem.get<std::string>());
  nlohmann::json terms = nlohmann::json::array();
  for (const TriangleDistanceTerms& t : r.mean_terms) {
    terms.push_back({{"geodesic", t.geodesic}, {"curvature", t.curvature}, {"texture", t.texture}});
  }
  const nlohmann::json report = report_json(c, built, r, parts, problems, terms, start);
  write_file_atomically(dir / "report.json", report.dump(1) + "\n");
  spdlog::info("wrote {} parts to {}", parts, c.out);
  return {.report = report, .values = {{"parts", {r.labels.begin(), r.labels.end()}}}};
}

/// The distance's, the texture's and the boundary smoothing's options.
void add_distance_options(CLI::App& command, PartitionOptions& options) {
  command
      .add_option("-w,--sensitivity", options.embedding.sensitivity,
                  "feature sensitivity w, on the model scaled to a unit box")
      ->default_val(options.embedding.sensitivity)
      ->check(finite_number(true))
      ->check(CLI::Range(0.0, 1.0));
  command
      .add_option("--texture-radius", options.distance.texture_radius,
                  "radius of the texture statistics each side of an edge, in the model's "
                  "units (about a texture period); 0 = 4 edge lengths of the FS mesh")
      ->default_val(options.distance.texture_radius)
      ->check(finite_number(true));
  command
      .add_option("--texture-samples", options.texture_sampling,
                  "where the texture statistics are sampled: fs (the FS mesh's triangles, the "
                  "paper) or input (the input's vertices, for textures finer than the FS mesh)")
      ->transform(one_of<TextureSampling>())
      ->default_str("fs");
  command
      .add_option("--texture-floor", options.distance.texture_floor,
                  "texture differences up to this many times their median count as none (the "
                  "noise inside one texture); 0 = the paper's texture distance")
      ->default_val(options.distance.texture_floor)
      ->check(finite_number(true));
  command
      .add_option("--smoothing-rounds", options.smoothing.rounds,
                  "boundary smoothing passes on the input mesh (0 = none)")
      ->default_val(options.smoothing.rounds)
      ->check(CLI::Range(0, 10));
  command
      .add_option("--band-rings", options.smoothing.band_rings,
                  "how far (vertex rings) a boundary may move when smoothed; 0 = twice the "
                  "finest FS level's edge length")
      ->default_val(options.smoothing.band_rings)
      ->check(CLI::Range(0, 100));
}

void register_partition(CLI::App& app, const GlobalOptions& global) {
  auto c = std::make_shared<PartitionCommand>();
  CLI::App* command = app.add_subcommand(
      "partition",
      "Hierarchical k-means segmentation into parts with the feature-sensitive distance "
      "(paper 001 §5): faces.seg, segmentation.ply, hierarchy.json, report.json");
  command->add_option("MESH", c->mesh, "input mesh")->required();
  command->add_option("-o,--out", c->out, "output folder (created if missing)")->required();
  command->add_option("-k", c->k, "parts at the first level")->check(CLI::Range(1, 1000));
  command->add_flag("--auto-k", c->auto_k,
                    "choose k from the seeds' distances (Katz & Tal); the default without -k");
  command->add_option("--max-k", c->options.kmeans.max_k, "the largest automatic k")
      ->default_val(c->options.kmeans.max_k)
      ->check(CLI::Range(2, 100));
  command
      ->add_option("--levels", c->options.levels,
                   "segmentation levels: each further one splits every part again (automatic k)")
      ->default_val(c->options.levels)
      ->check(CLI::Range(1, 4));
  command
      ->add_option("--weights", c->weights,
                   "c1,c2: weights of the geodesic and curvature distances; texture gets "
                   "1 - c1 - c2 (default 0.15,0.8)")
      ->delimiter(',')
      ->expected(2);
  command->add_option("--seed", c->options.kmeans.seed, "picks the first seed face")
      ->check(finite_number(true))
      ->default_val(c->options.kmeans.seed);
  command->add_option("--faces", c->options.coarse_faces, "triangles of the coarsest FS mesh")
      ->default_val(c->options.coarse_faces)
      ->check(CLI::Range(kMinTargetFaces, std::size_t(10'000'000)));
  command
      ->add_option("--max-region-faces", c->options.max_region_faces,
                   "refine a part on the finest FS level where it has fewer triangles")
      ->default_val(c->options.max_region_faces)
      ->check(CLI::Range(std::size_t(1), std::size_t(100'000'000)));
  add_distance_options(*command, c->options);
  add_non_manifold_option(*command, c->non_manifold);
  command->callback([c, &global] {
    resolve_partition_options(*c);
    check_output_folder(c->out);
    const StartTime start = std::chrono::steady_clock::now();
    const BuiltMesh built = read_mesh(c->mesh, {.non_manifold = c->non_manifold});
    spdlog::info("{}: {} vertices, {} faces", c->mesh, built.mesh.n_vertices(),
                 built.mesh.n_faces());
    ProgressBar bar(global, 3 + 2 * c->options.levels);
    partition_mesh(start, built, *c, [&bar](const std::string& stage) { bar.stage(stage); });
  });
}

}  // namespace reliefseg::cli
