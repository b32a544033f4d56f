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
  void build_adjacency(const SurfaceMesh& mesh, const EdgeData<double>& lengths);

  // The vertex graph in compressed rows (neighbours of v: offsets_[v] .. offsets_[v + 1]), so
  // the inner loop reads contiguous memory instead of walking halfedges.
  std::vector<Index> offsets_;
  std::vector<Index> neighbours_;
  std::vector<double> lengths_;
  std::vector<double> distance_;
  std::vector<Index> stamp_;  // distance_[v] is valid when stamp_[v] == run_
  Index run_ = 0;
  std::vector<Reached> reached_;
  std::vector<std::pair<double, Index>> heap_;
};

}  // namespace reliefseg
