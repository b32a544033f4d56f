#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reliefseg/parts/triangle_distance.h"

namespace reliefseg {

struct KMeansOptions {
  std::size_t k = 0;         ///< regions wanted; 0 = chosen automatically (see below)
  std::size_t max_k = 10;    ///< the largest k the automatic choice considers
  std::vector<Index> seeds;  ///< the user's seed faces (graph ids); if given, k = their count
  std::uint64_t seed = 1;    ///< picks the first seed face when none are given
  int max_iterations = 20;   ///< assignment and update rounds at most
  std::size_t probes = 32;   ///< sampled faces that estimate each region's sum of distances
};

struct KMeansResult {
  std::vector<int> labels;             ///< per target face, its region 0 .. k-1
  std::vector<Index> representatives;  ///< per region, its representative face (graph id)
  /// The picked seeds' distances to the seeds picked before them, in order (the first is
  /// infinite); the automatic k is read off this curve. Empty for user seeds.
  std::vector<double> seed_distances;
  double objective = 0;    ///< sum over faces of the distance to their representative
  int iterations = 0;      ///< of the kept run
  bool converged = false;  ///< the representatives stopped changing before max_iterations
};

/// The automatic k (after Katz & Tal 2003) from farthest seeds' distances
/// (KMeansResult::seed_distances, the first infinite): the k after which the next seed's
/// distance falls the most, measured as a ratio d[k] / d[k-1] (their first-derivative rule on a
/// log scale, so that one long part does not hide the drop after the last real one), or the
/// last k whose ratio is within 15% of that lowest one: parts that stand apart about as clearly
/// are not merged. k runs over 2 .. max_k (below seed_distances.size()); 2 when none does.
std::size_t automatic_k(std::span<const double> seed_distances, std::size_t max_k);

/// k-means clustering of triangles (paper 001 §5.1) on the faces `target` of a dual graph,
/// distances being shortest paths through the target's own faces (Dijkstra on the graph's
/// lengths; nothing is stored per pair, so memory is linear in the target's size):
/// 1. seeds: the user's, or a random first face and then, one at a time, the face farthest from
///    the seeds so far (the paper says the largest average distance to them; the farthest from
///    the nearest one cannot pick two seeds at the same extremity);
/// 2. each face joins the region of its nearest representative (one multi-source Dijkstra, so
///    regions are connected);
/// 3. each representative moves to the face of its region minimising the sum of distances over
///    the region (paths inside the region), the sum estimated from `probes` faces sampled from
///    the region (exact for smaller regions; distances are symmetric, so one Dijkstra per probe
///    scores every face; on the 19 PSB models exact medoids give the same mean score);
/// 2-3 repeat until the representatives stop changing or max_iterations.
/// Automatic k: seeds are picked up to max_k + 1 and k is automatic_k of their distances. Faces
/// of a component of the target that holds no representative (more components than regions)
/// join region 0.
/// \throw InvalidInput if the target is empty or names a face outside the graph, k exceeds the
///        target's size, a user seed is not in the target or is repeated, max_k < 2,
///        max_iterations < 1 or probes < 1.
KMeansResult kmeans_segmentation(const FaceGraph& graph, std::span<const Index> target,
                                 const KMeansOptions& options = {});

}  // namespace reliefseg
