#pragma once

// The work of the subcommands that compute a result, on a mesh already read: what `reliefseg
// classify|extract|partition|remesh` run after reading MESH, and what the workbench
// (`reliefseg serve`) runs on the mesh a session holds. Each writes its outputs into the
// command's `out` folder (docs/formats.md) and returns its report with the values the
// workbench colours the mesh by.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/parts/fs_hierarchy.h"
#include "reliefseg/parts/partition.h"
#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/reuse/height_map.h"
#include "reliefseg/reuse/relief_base.h"
#include "reliefseg/scan/scan_proxy.h"

namespace reliefseg::cli {

/// Called as each stage of a command starts, with the stage's name.
using StageCallback = std::function<void(const std::string& stage)>;

/// What a command wrote, as the workbench shows it.
struct CommandResult {
  nlohmann::json report;  ///< the report file's content
  /// Named values per vertex or per face (triangle) of the mesh the command ran on.
  std::map<std::string, std::vector<float>> values;
};

/// When a command started: its report's total seconds count from it (reading included).
using StartTime = std::chrono::steady_clock::time_point;

struct ClassifyCommand {
  std::string mesh, spots, out;  ///< `mesh` and `spots` name the inputs in the report
  TrainingSpots training;
  ClassificationOptions options;
  ProxyOptions proxy;
};

/// Classifies `built` and writes classification.{txt,ply,json} and decision_values.npy.
/// Values per vertex: `labels` (1 relief), `decision_values`, `outliers` (1 at a training vertex
/// the SVM labels against its spot).
CommandResult classify_mesh(StartTime start, const BuiltMesh& built, const ClassifyCommand& c,
                            const StageCallback& stage);

struct ExtractCommand {
  std::string mesh, spots, contour, out;  ///< the inputs' names, for the report
  std::optional<TrainingSpots> training;
  std::vector<Curve> contours;
  ExtractionOptions options;
  ProxyOptions proxy;
  std::optional<ReliefBaseOptions> base;  ///< --base: the base under the result, as relief-base
  HeightMapOptions height_map;
};

/// Extracts the relief of `built` and writes labels.txt, boundary.json, relief.ply,
/// background.ply, segmentation.ply, snake.json (smoothed.ply too when smoothing ran) and
/// report.json. Values per vertex: `labels` (1 relief; none without a result).
/// \throw NoResult (after writing snake.json and report.json) when the method's checks fail.
CommandResult extract_mesh(StartTime start, const BuiltMesh& built, const ExtractCommand& c,
                           const StageCallback& stage);

/// Whether `name` is one of write_relief_base's files.
bool is_relief_base_output(const std::string& name);

/// The base under `relief` (a mesh on `mesh`'s surface; `labels` 1 on the relief's vertices),
/// written to `dir`: base.ply (the relief's connectivity), filled.ply, height.npy,
/// heightmap.png, heightmap_mask.png, heightmap_preview.png, heightmap.npy, heightmap.json.
/// Returns the report's part: the period, the cutoff, the fit's data, the heights, seconds.
nlohmann::json write_relief_base(const std::filesystem::path& dir, const SurfaceMesh& mesh,
                                 std::span<const std::uint8_t> labels, const SurfaceMesh& relief,
                                 const ReliefBaseOptions& options, const HeightMapOptions& pixel,
                                 const StageCallback& stage);

struct PartitionCommand {
  std::string mesh, out;
  std::size_t k = 0;
  bool auto_k = false;
  std::vector<double> weights;
  PartitionOptions options;
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
};

/// Applies -k, --auto-k and --weights to `c.options`.
/// \throw CLI::ValidationError if they contradict each other or are out of range.
void resolve_partition_options(PartitionCommand& c);

/// Partitions `built` (options resolved) and writes faces.seg, segmentation.ply,
/// hierarchy.json and report.json. Values per face: `parts` (the part's id).
CommandResult partition_mesh(StartTime start, const BuiltMesh& built, const PartitionCommand& c,
                             const StageCallback& stage);

struct RemeshCommand {
  std::string mesh, out;
  FsRemeshingOptions remeshing;
  FsHierarchyOptions hierarchy;
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
};

/// Remeshes `built` and writes levelK.ply, the face maps and report.json. No values.
CommandResult remesh_mesh(StartTime start, const BuiltMesh& built, const RemeshCommand& c,
                          const StageCallback& stage);

}  // namespace reliefseg::cli
