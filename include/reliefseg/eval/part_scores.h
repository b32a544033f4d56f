#pragma once

#include <span>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// The Princeton Segmentation Benchmark's measures of one segmentation against another (Chen,
/// Golovinskiy, Funkhouser, "A Benchmark for 3D Mesh Segmentation", 2009, §4). All are 0 for
/// identical segmentations and grow with disagreement; counts are over faces, as the benchmark's
/// own evaluation code does.
struct PartScores {
  /// Mean geodesic distance from the cut vertices of each segmentation to the nearest cut vertex
  /// of the other (pooled over both directions, as the benchmark computes it), over the mean
  /// distance from the surface to its centroid. NaN when either has no cut.
  double cut_discrepancy = 0;
  double hamming = 0;     ///< (Rm + Rf) / 2
  double hamming_rm = 0;  ///< missing rate: 1 - sum over truth segments of the best overlap / #F
  double hamming_rf = 0;  ///< false-alarm rate: the same from the predicted segments
  double rand_index = 0;  ///< 1 - Rand index (the benchmark reports the dissimilarity)
  double gce = 0;         ///< global consistency error (Martin et al. 2001)
  double lce = 0;         ///< local consistency error
};

/// Compares a predicted per-face segmentation with a true one (segment ids are any integers).
/// Geodesic distances for the cut discrepancy follow mesh edges (core/dijkstra.h).
/// \throw InvalidInput if either does not have one id per face.
PartScores compare_segmentations(const SurfaceMesh& mesh, std::span<const int> predicted,
                                 std::span<const int> truth);

/// The mean of each measure, as the benchmark averages over the human segmentations; the cut
/// discrepancy over those where it is defined.
PartScores average(std::span<const PartScores> scores);

}  // namespace reliefseg
