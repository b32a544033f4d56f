#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/surface_mesh.h"
#include "reliefseg/texture/ball_statistics.h"

namespace reliefseg {

/// How the balls of the texture features are collected (paper 000 §4.1.1).
enum class Neighbourhood {
  Geodesic,   ///< vertices within a distance along mesh edges (bounded Dijkstra)
  Euclidean,  ///< vertices within a Euclidean distance, reached without leaving the ball
};

/// The balls of radius r/4, r/2 and r around a vertex from one traversal: the vertex itself,
/// the rest of ball r/4, then the vertices that ball r/2 adds, then those ball r adds.
struct Balls {
  std::vector<Vertex> vertices;
  std::array<std::size_t, 3> end{};  ///< ball k is vertices[0, end[k]); k = 0: r/4, 1: r/2, 2: r

  std::span<const Vertex> ball(int k) const { return {vertices.data(), end[k]}; }
};

/// Collects balls for many vertices, reusing its workspace (one instance per thread). Geodesic
/// balls of up to kBatch vertices come from one shared traversal (BatchedBoundedDijkstra), so
/// pass vertices that lie near each other together.
class BallCollector {
 public:
  static constexpr int kBatch = BatchedBoundedDijkstra::kLanes;
  /// A property's moments over one centre's balls r/4, r/2, r.
  using Moments = std::array<BallMoments, 3>;

  BallCollector(const SurfaceMesh& mesh, Neighbourhood kind, double radius);

  /// Finds the balls around 1-kBatch centres; balls() and moments() then describe them, in the
  /// centres' order.
  void collect(std::span<const Vertex> centres);
  /// The balls as vertex lists.
  std::span<const Balls> balls();
  /// The moments of `values` over each centre's balls, into out[0, #centres); the sums of
  /// squares only with `squares` (without, they may be 0). Geodesic balls take them straight from
  /// the traversal's distances, without lists.
  void moments(const VertexData<double>& values, bool squares, std::span<Moments> out);

 private:
  static constexpr std::size_t kChunk = 2;  // lanes per pass of moments(): one SSE2 vector
  template <bool kSquares>
  void add_lanes(std::size_t first, std::span<Moments> out) const;
  void euclidean(Vertex centre, Balls& balls);

  const SurfaceMesh& mesh_;
  Neighbourhood kind_;
  std::array<double, 3> limits_;  // radii of the balls: r/4, r/2, r
  std::vector<Vertex> centres_;
  std::optional<BatchedBoundedDijkstra> dijkstra_;  // geodesic balls only
  std::vector<Index> stamp_;
  Index run_ = 0;
  std::vector<Reached> found_;
  std::array<Balls, kBatch> balls_;
  std::array<std::vector<Index>, 4> rings_;  // rings 0-2 of one ball, and the rest
  std::vector<double> values_;               // the values at the reached vertices
};

/// Positions in `vertices` in groups of up to BallCollector::kBatch whose vertices lie near each
/// other: each group grows breadth-first through mesh edges from its first vertex, among the
/// given vertices only. Every position is in exactly one group.
std::vector<std::vector<std::size_t>> nearby_batches(const SurfaceMesh& mesh,
                                                     std::span<const Vertex> vertices);

}  // namespace reliefseg
