#pragma once

#include <span>
#include <vector>

#include "reliefseg/parts/fs_embedding.h"

namespace reliefseg {

struct BoundarySmoothingOptions {
  int rounds = 1;               ///< passes over all boundaries; 0 = no smoothing
  int band_rings = 3;           ///< vertex rings either side of a boundary it may move within
  double bending_weight = 0.5;  ///< beta, the bending term's weight against tension (1)
};

struct BoundarySmoothingResult {
  std::vector<int> labels;   ///< per face, after smoothing
  std::size_t segments = 0;  ///< boundary pieces smoothed (per round)
  std::size_t branching_vertices = 0;
  std::size_t faces_changed = 0;  ///< faces the smoothing moved to the other side
  std::size_t island_faces = 0;   ///< faces of smaller pieces merged into a neighbour
};

/// Feature-sensitive smoothing of region boundaries (paper 001 §5.3) on a per-face segmentation.
/// Boundaries are split at branching vertices (three or more regions, or a boundary meeting the
/// mesh's border), which stay fixed; a closed boundary without any is split at two vertices far
/// apart along it. Where a region touches itself at a vertex, its boundary goes on along the fan
/// of faces it came by. Each piece between regions a and b is replaced by the edge path between its
/// ends that minimises a discrete spline-in-tension energy measured in R^6,
///   E = sum |e_i| + beta l^2 sum |t_{i+1} - t_i|^2 / ((|e_i| + |e_{i+1}|) / 2),
/// (t the unit R^6 directions of consecutive edges, l the mean R^6 edge length), found exactly
/// by Dijkstra over directed edges inside the band of faces of a and b within band_rings rings
/// of the piece (or as many rings as the piece has vertices, if fewer: a piece moves no farther
/// than its length, and the short ones between fringes of branching vertices, which a fine scan
/// has where three mapped boundaries meet, stay cheap). R^6 lengths grow across creases, so the
/// path does not zigzag over them. The band's faces then take the region of the side of the new
/// path they lie on (the other pieces are walls); a band the path does not separate is left as it
/// was. Last, every region is left in one piece: its smaller pieces join the neighbouring region
/// they share most edges with (not done when rounds = 0).
/// \throw InvalidInput if labels are not one per face, rounds or the bending weight is negative,
///        or band_rings < 1.
BoundarySmoothingResult smooth_boundaries(const SurfaceMesh& mesh, const FsEmbedding& embedding,
                                          std::span<const int> labels,
                                          const BoundarySmoothingOptions& options = {});

}  // namespace reliefseg
