#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <mutex>
#include <span>
#include <unordered_map>

#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

/// What a cache has computed so far.
struct TextureFeatureCacheStats {
  std::size_t rows_computed = 0;     ///< vertices whose 81 features were computed
  std::size_t columns_computed = 0;  ///< features computed at every vertex
};

/// The texture features of one mesh, kept as they are computed, so that asking again costs
/// only what was not asked before: the 81 features' rows at vertices (the training vertices),
/// and features' columns at every vertex (the selected features). The values are those of
/// texture_features up to rounding (a vertex's values computed among other vertices differ in
/// the last bits: at most 3e-15 on the cache's test scene). One radius, bin count and ball kind at
/// a time: asking with others drops what was kept. A classification after its spots were edited
/// (the workbench's sessions keep one cache per mesh) computes the features of the new spots'
/// vertices and of the selected features not computed yet. Holds a reference to the mesh;
/// thread-safe (one computation at a time).
class TextureFeatureCache {
 public:
  explicit TextureFeatureCache(const SurfaceMesh& mesh) : mesh_(mesh) {}

  const SurfaceMesh& mesh() const { return mesh_; }

  /// texture_features(mesh, options, at). \throw InvalidInput as texture_features, and if
  ///        options.radius is 0 (give the radius resolved: the default depends on `at`).
  FeatureMatrix features(const TextureFeatureOptions& options, std::span<const Vertex> at);
  /// texture_features(mesh, options), at every vertex.
  FeatureMatrix features(const TextureFeatureOptions& options);

  TextureFeatureCacheStats stats() const;

 private:
  void use(const TextureFeatureOptions& options);

  const SurfaceMesh& mesh_;
  mutable std::mutex mutex_;
  double radius_ = 0;
  int bins_ = 0;
  Neighbourhood neighbourhood_ = Neighbourhood::Geodesic;
  std::unordered_map<Index, Eigen::Matrix<double, 1, kFeatureCount>> rows_;  ///< by vertex
  std::map<int, Eigen::VectorXd> columns_;                                   ///< by feature id
  TextureFeatureCacheStats stats_;
};

}  // namespace reliefseg
