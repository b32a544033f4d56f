#include "reliefseg/parts/partition.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "detail/timing.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

namespace {

using detail::seconds_since;
using Clock = std::chrono::steady_clock;

class Partitioner {
 public:
  Partitioner(const SurfaceMesh& input, const PartitionOptions& options)
      : input_(input), options_(options) {}

  PartitionResult run() {
    const auto start = Clock::now();
    build_hierarchy();
    // Every FS level's faces start in the root region; children are pushed down the levels.
    for (const FsLevel& level : hierarchy_.levels) {
      region_of_.emplace_back(level.mesh.mesh.n_faces(), 0);
      result_.fs_level_faces.push_back(level.mesh.mesh.n_faces());
    }
    result_.regions.push_back({});
    std::vector<int> frontier{0};
    for (int depth = 1; depth <= options_.levels; ++depth) {
      std::vector<int> next;
      for (const int region : frontier) {
        const int level = depth == 1 ? 0 : level_for(region);
        split(region, level, depth == 1 ? options_.k : 0);
        next.insert(next.end(), result_.regions[region].children.begin(),
                    result_.regions[region].children.end());
      }
      frontier = std::move(next);
    }
    map_to_input();
    smooth();
    result_.seconds.total = seconds_since(start);
    return std::move(result_);
  }

 private:
  /// Reports a stage when it differs from the last one reported.
  void progress(std::string_view stage) {
    if (!options_.progress || stage == last_stage_) return;
    last_stage_ = stage;
    options_.progress(stage);
  }

  void build_hierarchy() {
    progress("remeshing");
    const auto start = Clock::now();
    FsRemeshingOptions remesh;
    remesh.target_faces = options_.coarse_faces;
    remesh.embedding = options_.embedding;
    check_hierarchy_faces(input_.n_faces(), remesh.target_faces, options_.levels - 1);
    const ClosestPointQuery tree(input_);  // shared by the remeshing and the hierarchy
    FsRemeshing coarsest = fs_remesh(tree, remesh);
    embedding_ = coarsest.embedding;
    hierarchy_ = fs_hierarchy(tree, coarsest, {.levels = options_.levels - 1});
    distances_.resize(hierarchy_.levels.size());
    result_.seconds.remeshing = seconds_since(start);
  }

  const FaceGraph& graph(int level) {
    if (!distances_[level]) {
      progress("distances");
      const auto start = Clock::now();
      const FsMesh& fs = hierarchy_.levels[level].mesh;
      if (options_.texture_sampling == TextureSampling::FsMesh) {
        distances_[level] = triangle_distances(fs, options_.distance);
      } else {
        if (!input_samples_) {
          input_samples_ =
              input_texture_samples(input_, embedding_.points, options_.distance.distortion);
        }
        distances_[level] = triangle_distances(fs, *input_samples_, options_.distance);
      }
      result_.mean_terms.push_back(distances_[level]->mean_terms);
      result_.seconds.distances += seconds_since(start);
    }
    return distances_[level]->graph;
  }

  /// The finest level at or below which `region` has fewer than max_region_faces triangles, not
  /// coarser than the level its parent was clustered on.
  int level_for(int region) const {
    const int parent_level = result_.regions[result_.regions[region].parent].segmented_on;
    int level = parent_level;
    for (int l = parent_level + 1; l < int(hierarchy_.levels.size()); ++l) {
      std::size_t count = 0;
      for (const int r : region_of_[l]) count += r == region;
      if (count >= options_.max_region_faces) break;
      level = l;
    }
    return level;
  }

  void split(int region, int level, std::size_t k) {
    const FaceGraph& g = graph(level);
    progress("clustering");
    const auto start = Clock::now();
    std::vector<Index> target;
    for (std::size_t f = 0; f < region_of_[level].size(); ++f) {
      if (region_of_[level][f] == region) target.push_back(Index(f));
    }
    KMeansOptions kmeans = options_.kmeans;
    kmeans.k = k;
    kmeans.seeds.clear();
    const KMeansResult clusters = kmeans_segmentation(g, target, kmeans);
    PartRegion& r = result_.regions[region];
    r.segmented_on = level;
    r.fs_faces = target.size();
    if (k == 0) r.seed_distances = clusters.seed_distances;
    const int first_child = int(result_.regions.size());
    const std::size_t count = clusters.representatives.size();
    for (std::size_t c = 0; c < count; ++c) {
      result_.regions[region].children.push_back(first_child + int(c));
      result_.regions.push_back({.parent = region, .depth = result_.regions[region].depth + 1});
    }
    for (std::size_t i = 0; i < target.size(); ++i) {
      region_of_[level][target[i]] = first_child + clusters.labels[i];
    }
    for (std::size_t c = 0; c < count; ++c) {
      result_.regions[first_child + int(c)].fs_faces =
          std::size_t(std::count(clusters.labels.begin(), clusters.labels.end(), int(c)));
    }
    // Finer levels inherit through the parent maps.
    for (std::size_t l = level + 1; l < hierarchy_.levels.size(); ++l) {
      const std::vector<Index>& parent = hierarchy_.levels[l].parent;
      for (std::size_t f = 0; f < parent.size(); ++f) {
        if (region_of_[l][f] == region) region_of_[l][f] = region_of_[l - 1][parent[f]];
      }
    }
    result_.seconds.clustering += seconds_since(start);
  }

  void map_to_input() {
    progress("mapping");
    const auto start = Clock::now();
    int label = 0;
    for (PartRegion& r : result_.regions) {
      if (r.children.empty()) r.label = label++;
    }
    const FsLevel& finest = hierarchy_.levels.back();
    const std::vector<int>& region = region_of_.back();
    labels_.resize(input_.n_faces());
    for (std::size_t f = 0; f < labels_.size(); ++f) {
      labels_[f] = result_.regions[region[finest.face_of_input[f]]].label;
    }
    result_.seconds.mapping = seconds_since(start);
  }

  void smooth() {
    progress("smoothing");
    const auto start = Clock::now();
    BoundarySmoothingOptions smoothing = options_.smoothing;
    if (smoothing.band_rings == 0) {
      // Mapping leaves boundaries as ragged as the finest FS level's triangles are wide.
      const double ratio = mean_edge_length(hierarchy_.levels.back().mesh.mesh) /
                           std::max(mean_edge_length(input_), 1e-300);
      smoothing.band_rings = std::max(3, int(std::ceil(2 * ratio)));
    }
    result_.band_rings = smoothing.band_rings;
    result_.smoothing = smooth_boundaries(input_, embedding_, labels_, smoothing);
    result_.labels = std::move(result_.smoothing.labels);
    result_.smoothing.labels.clear();
    std::vector<std::size_t> sizes(result_.regions.size(), 0);
    for (const int l : result_.labels) ++sizes[l];
    for (PartRegion& r : result_.regions) {
      if (r.label >= 0) r.input_faces = sizes[r.label];
    }
    result_.seconds.smoothing = seconds_since(start);
  }

  const SurfaceMesh& input_;
  const PartitionOptions& options_;
  FsEmbedding embedding_;
  FsHierarchy hierarchy_;
  std::optional<TextureSamples> input_samples_;  // TextureSampling::Input: made once
  std::vector<std::optional<TriangleDistances>> distances_;
  std::vector<std::vector<int>> region_of_;  // per FS level, per face: its current leaf region
  std::vector<int> labels_;
  PartitionResult result_;
  std::string_view last_stage_;
};

}  // namespace

PartitionResult partition(const SurfaceMesh& input, const PartitionOptions& options) {
  if (options.levels < 1) throw InvalidInput("partition: levels must be at least 1");
  if (options.max_region_faces < 1) throw InvalidInput("partition: max_region_faces must be >= 1");
  return Partitioner(input, options).run();
}

}  // namespace reliefseg
