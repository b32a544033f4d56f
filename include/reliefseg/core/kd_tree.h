#pragma once

#include <memory>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

struct Neighbour {
  Vertex vertex;
  double distance = 0;  ///< Euclidean, in model units
};

/// kd-tree over the vertex positions (nanoflann), for radius and k-nearest queries. It copies
/// the positions, so it stays valid if the mesh moves on; queries are thread-safe.
class VertexKdTree {
 public:
  explicit VertexKdTree(const SurfaceMesh& mesh);
  /// Over any points (a polyline's samples, say): neighbours then index `points`.
  explicit VertexKdTree(std::vector<Vec3> points);
  ~VertexKdTree();
  VertexKdTree(VertexKdTree&&) noexcept;
  VertexKdTree& operator=(VertexKdTree&&) noexcept;

  /// The nearest vertex. \throw InvalidInput if the mesh has no vertices.
  Neighbour nearest(const Vec3& p) const;
  /// The k nearest vertices (fewer if the mesh has fewer), nearest first.
  std::vector<Neighbour> k_nearest(const Vec3& p, std::size_t k) const;
  /// Every vertex within `radius` of p (inclusive), nearest first.
  std::vector<Neighbour> within_radius(const Vec3& p, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reliefseg
