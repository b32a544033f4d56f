#pragma once

#include <array>
#include <span>
#include <vector>

#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// How the balls of the texture features are collected (paper 000 §4.1.1).
enum class Neighbourhood {
  Geodesic,   ///< vertices within a distance along mesh edges (bounded Dijkstra)
  Euclidean,  ///< vertices within a Euclidean distance, reached without leaving the ball
};

/// The balls of radius r/4, r/2 and r around a vertex from one traversal: the vertices sorted by
/// distance, and where each smaller ball ends. The vertex itself comes first.
struct Balls {
  std::vector<Vertex> vertices;
  std::array<std::size_t, 3> end{};  ///< ball k is vertices[0, end[k]); k = 0: r/4, 1: r/2, 2: r

  std::span<const Vertex> ball(int k) const { return {vertices.data(), end[k]}; }
};

/// Collects balls for many vertices, reusing its workspace (one instance per thread).
class BallCollector {
 public:
  BallCollector(const SurfaceMesh& mesh, Neighbourhood kind, double radius);
  const Balls& around(Vertex v);

 private:
  const SurfaceMesh& mesh_;
  Neighbourhood kind_;
  double radius_;
  BoundedDijkstra dijkstra_;
  std::vector<Index> stamp_;
  Index run_ = 0;
  std::vector<Reached> found_;
  Balls balls_;
};

}  // namespace reliefseg
