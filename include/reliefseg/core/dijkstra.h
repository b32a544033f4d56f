#pragma once

#include <limits>
#include <span>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

struct Reached {
  Vertex vertex;
  double distance = 0;
};

/// The vertex graph in compressed rows (the arcs out of v: arcs[offsets[v] .. offsets[v + 1]]),
/// so traversals read contiguous memory instead of walking halfedges.
struct VertexGraph {
  struct Arc {
    Index to;
    double length;
  };
  /// \throw InvalidInput if there is not one finite, non-negative length per edge.
  VertexGraph(const SurfaceMesh& mesh, const EdgeData<double>& edge_lengths);

  std::vector<Index> offsets;
  std::vector<Arc> arcs;
};

/// Shortest paths along mesh edges from a set of sources, stopped at a radius: the geodesic
/// balls of paper 000 §4.1. Edge lengths are Euclidean or the caller's (e.g. the R^6
/// feature-sensitive metric of paper 001 §3). Graph paths overestimate surface geodesics: by
/// 6.8% on average on a jittered grid with random diagonals (docs/geodesics.md); use
/// HeatGeodesicSolver where accuracy matters more than locality.
/// The workspace is reused between runs (cost proportional to the ball, not the mesh), so use
/// one instance per thread.
class BoundedDijkstra {
 public:
  /// Euclidean edge lengths.
  explicit BoundedDijkstra(const SurfaceMesh& mesh);
  /// The caller's edge lengths (copied).
  /// \throw InvalidInput if there is not one finite, non-negative length per edge.
  BoundedDijkstra(const SurfaceMesh& mesh, const EdgeData<double>& edge_lengths);

  /// Every vertex within `max_distance` of its nearest source, nearest first (sources at 0).
  /// \throw InvalidInput for an invalid source vertex.
  const std::vector<Reached>& run(std::span<const Vertex> sources,
                                  double max_distance = std::numeric_limits<double>::infinity());
  /// Same from sources that start at given distances (e.g. the corners of a face around a
  /// point inside it); sources farther than `max_distance` are dropped.
  const std::vector<Reached>& run(std::span<const Reached> sources,
                                  double max_distance = std::numeric_limits<double>::infinity());

 private:
  VertexGraph graph_;
  std::vector<double> distance_;
  std::vector<Index> stamp_;  // distance_[v] is valid when stamp_[v] == run_
  Index run_ = 0;
  std::vector<Reached> reached_;
  std::vector<std::pair<double, Index>> heap_;
};

/// The balls of radius `max_distance` around up to kLanes sources at once: one label-correcting
/// pass over the union of their balls (a bucket queue of width max_distance / 32), with the
/// sources' distances side by side in SIMD lanes, instead of one Dijkstra per source. The
/// distances within max_distance are BoundedDijkstra's (the same shortest-path sums); sources near
/// each other share most of the work (about 3x less time per source for 8 neighbouring vertices,
/// balls of 8 edge lengths; docs/geodesics.md). One instance per thread.
class BatchedBoundedDijkstra {
 public:
  static constexpr int kLanes = 8;

  explicit BatchedBoundedDijkstra(const SurfaceMesh& mesh);

  /// Runs from 1-kLanes sources (lane i: sources[i]) up to a finite, positive `max_distance`.
  /// \throw InvalidInput for an invalid source, too many sources or a bad distance.
  void run(std::span<const Vertex> sources, double max_distance);

  /// The vertices the pass touched, in no particular order: every vertex within max_distance
  /// of a source, and the neighbours of those.
  std::span<const Index> reached() const { return vertices_; }
  /// The distances from the sources to reached()[i] (lane k: sources[k]); exact up to
  /// max_distance, and greater than max_distance (possibly infinity) beyond it, in particular
  /// in the lanes past the number of sources.
  std::span<const double, kLanes> distances(std::size_t i) const {
    return std::span<const double, kLanes>(lanes_[i].d, kLanes);
  }

 private:
  struct alignas(64) Lanes {
    double d[kLanes];
  };
  Index slot(Index v) { return stamp_[v] == run_ ? slot_[v] : new_slot(v); }
  Index new_slot(Index v);

  VertexGraph graph_;
  std::vector<Index> stamp_, slot_;  // slot_[v] indexes vertices_ when stamp_[v] == run_
  Index run_ = 0;
  std::vector<Index> vertices_;
  std::vector<Lanes> lanes_;
  std::vector<int> bucket_of_;  // per slot: the bucket it waits in, -1 when not queued
  std::vector<std::vector<Index>> buckets_;
};

}  // namespace reliefseg
