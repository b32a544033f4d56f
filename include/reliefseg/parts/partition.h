#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "reliefseg/parts/boundary_smoothing.h"
#include "reliefseg/parts/fs_hierarchy.h"
#include "reliefseg/parts/kmeans_segmentation.h"

namespace reliefseg {

/// Where the texture term's statistics (eq. 7) are sampled.
enum class TextureSampling {
  FsMesh,  ///< each FS level's own triangles (the paper)
  Input,   ///< the input's vertices, for textures finer than the FS mesh resolves
};

struct PartitionOptions {
  std::size_t k = 0;                     ///< regions at the first level; 0 = automatic
  int levels = 1;                        ///< segmentation levels (depth of the region tree)
  std::size_t coarse_faces = 4000;       ///< triangles of the coarsest FS mesh
  std::size_t max_region_faces = 10000;  ///< a region is refined on the finest FS level where it
                                         ///< has fewer triangles than this
  FsEmbeddingOptions embedding;          ///< w and the normals
  TriangleDistanceOptions distance;      ///< c1, c2, eta, n, ...
  KMeansOptions kmeans;                  ///< seed, max_k, iterations, probes (its k, seeds unused)
  /// Where the texture statistics are sampled; with Input, the input's vertices are sampled for
  /// every level, their distortion computed once (with distance.distortion's n).
  TextureSampling texture_sampling = TextureSampling::FsMesh;
  /// Boundary smoothing on the input; band_rings 0 (the default here) = twice the finest FS
  /// level's mean edge length over the input's, at least 3.
  BoundarySmoothingOptions smoothing{.band_rings = 0};
  /// Called with the name of each stage as it starts: "remeshing", "distances" (each FS level's
  /// first use) and "clustering" (repeats collapsed), "mapping", "smoothing"; the library never
  /// prints.
  std::function<void(std::string_view)> progress;
};

/// One node of the region tree; the root (id 0) is the whole mesh.
struct PartRegion {
  int parent = -1;
  int depth = 0;                ///< 0 for the root
  int segmented_on = -1;        ///< FS level its children were clustered on; -1 for a leaf
  std::size_t fs_faces = 0;     ///< its triangles on that level (leaves: on their parent's level)
  std::size_t input_faces = 0;  ///< its input faces after mapping and smoothing (leaves)
  std::vector<int> children;
  int label = -1;  ///< leaves: the id written per input face
  /// Split with the automatic k: its seeds' distances, the curve its k was read off
  /// (kmeans_segmentation); empty otherwise.
  std::vector<double> seed_distances;
};

struct PartitionTimings {
  double remeshing = 0, distances = 0, clustering = 0, mapping = 0, smoothing = 0, total = 0;
};

struct PartitionResult {
  std::vector<int> labels;                  ///< per input face, its leaf's label 0 .. #leaves - 1
  std::vector<PartRegion> regions;          ///< the tree, parents before children
  std::vector<std::size_t> fs_level_faces;  ///< triangles of each FS level, coarsest first
  std::vector<TriangleDistanceTerms> mean_terms;  ///< per FS level whose distances were used
  BoundarySmoothingResult smoothing;              ///< its labels are moved into `labels`
  int band_rings = 0;                             ///< the smoothing band used
  PartitionTimings seconds;
};

/// Hierarchical segmentation of a mesh into parts (paper 001 §5): the FS remeshing hierarchy
/// (levels - 1 finer levels above the coarsest), k-means on the coarsest level's triangles with
/// the feature-sensitive distance, then each region of the last level clustered again (automatic
/// k) on the finest level where it has fewer than max_region_faces triangles, down to `levels`;
/// the leaves mapped to the input's faces through the hierarchy's face maps, and their
/// boundaries smoothed in R^6. Deterministic for a given kmeans.seed.
/// \throw InvalidInput if levels < 1, max_region_faces < 1, k is larger than the coarsest
///        level's triangle count, or as fs_remesh, triangle_distances, kmeans_segmentation.
PartitionResult partition(const SurfaceMesh& input, const PartitionOptions& options = {});

}  // namespace reliefseg
