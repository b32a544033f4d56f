#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

#include "reliefseg/core/closest_point.h"
#include "reliefseg/parts/fs_embedding.h"

namespace reliefseg {

/// A mesh on the input surface with R^6 coordinates: one level of the feature-sensitive
/// hierarchy (paper 001 §3-4). Positions are in the input's units.
struct FsMesh {
  SurfaceMesh mesh;
  VertexData<SurfacePoint> on_input;  ///< where each vertex lies on the input mesh
  VertexData<Vec6> points;            ///< its R^6 point (FsEmbedding::point of on_input)
};

/// Fewer triangles cannot follow a surface: relaxation draws them together.
inline constexpr std::size_t kMinTargetFaces = 100;

/// The most triangles a remeshed level (the coarsest or a finer one) may have for an input of
/// `input_faces`: 64 times the input, or 1M for a coarser input. Its vertices lie on the input
/// surface, so finer triangles add no detail, only memory (50M faces asked of a 13k-face input
/// grew past 10 GB).
constexpr std::size_t max_remeshed_faces(std::size_t input_faces) {
  return std::max<std::size_t>(1'000'000, 64 * input_faces);
}

struct FsRemeshingOptions {
  /// Triangles wanted: met within a few percent (the bird scene at 1M-10M vertices within 1%
  /// with FsNormals::Auto; 7-14% under with 1-ring or quadric normals there).
  std::size_t target_faces = 10000;
  FsEmbeddingOptions embedding;  ///< w and the normal estimate
  int iterations = 10;           ///< rounds of split, collapse, flip and relaxation
  /// Called after each round with (round, iterations); the library never prints.
  std::function<void(int, int)> progress;
};

struct FsRemeshing {
  FsMesh mesh;
  FsEmbedding embedding;     ///< of the input mesh
  double target_length = 0;  ///< final target edge length in R^6 (scaled model units)
  double seconds = 0;        ///< embedding and remeshing
};

/// Isotropic remeshing in the feature-sensitive metric (paper 001 §3): every length is measured
/// in R^6, so the result is near-equilateral in R^6, that is small and elongated along sharp
/// features and large on flat parts. The paper uses a particle method (Lai et al. 2006); this is
/// the equivalent edge-based method of Botsch & Kobbelt (2004): split edges longer than 4/3 L,
/// collapse those shorter than 4/5 L, flip towards valence 6 (4 on the boundary), relax every
/// interior vertex towards the R^6 centroid of its neighbours within the input face's linear
/// map, and project it back onto the input surface. L follows from the input's R^6 area and the
/// target count, corrected after every round but the last two to meet the count. Boundary
/// vertices stay on the input's boundary; topology (genus, boundary loops) is kept.
/// FsNormals::Auto takes Patch normals of half the R^3 edge of target_faces equilateral triangles
/// (FsEmbedding::patch_radius) for an input of at least 16 times target_faces triangles, the
/// one-ring's otherwise or where w = 0; Patch with patch_radius 0 takes the same radius.
/// \throw InvalidInput if the mesh has no faces or zero area, is a triangle soup (most faces
///        share no edge: weld it, ReadOptions::weld), target_faces < kMinTargetFaces or above
///        max_remeshed_faces, iterations < 1, or as fs_embedding.
FsRemeshing fs_remesh(const SurfaceMesh& input, const FsRemeshingOptions& options = {});
/// The same on the mesh `input` searches, whose tree the call shares (at 1M vertices a tree
/// takes 0.9 s to build; the hierarchy and the quality measures can share it too).
FsRemeshing fs_remesh(const ClosestPointQuery& input, const FsRemeshingOptions& options = {});

}  // namespace reliefseg
