#pragma once

#include <algorithm>
#include <initializer_list>
#include <numeric>
#include <span>
#include <vector>

#include <Eigen/Eigenvalues>

#include "../core/detail/statistics.h"
#include "../core/detail/timing.h"
#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg::detail {

struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit

  double offset(const Vec3& p) const { return (p - point).dot(normal); }
};

/// The least-squares plane of some vertices (through their centroid, normal to their least
/// spread), its normal on the side their vertex `normals` face on the whole.
inline Plane fit_plane(const SurfaceMesh& mesh, std::span<const Vertex> vertices,
                       const VertexData<Vec3>& normals) {
  Vec3 centroid = Vec3::Zero(), facing = Vec3::Zero();
  for (Vertex v : vertices) centroid += mesh.position(v), facing += normals[v];
  centroid /= double(vertices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (Vertex v : vertices) {
    const Vec3 d = mesh.position(v) - centroid;
    covariance += d * d.transpose();
  }
  Vec3 normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
  if (normal.dot(facing) < 0) normal = -normal;
  return {centroid, normal};
}

/// The side of an open snake on which `score(i, frame, q)` sums larger, over the surface points
/// q at each of `distances` across every snaxel i, both ways (Left when they tie).
template <class Score>
SnakeSide side_scoring_more(const SnakeCurve& snake, const SurfaceMesh& mesh,
                            const ClosestPointQuery& surface, const VertexData<Vec3>& normals,
                            std::initializer_list<double> distances, Score score) {
  const std::vector<SnaxelFrame> frames = snaxel_frames(snake, mesh, normals, SnakeSide::Left);
  double left = 0;
  for (std::size_t i = 0; i < snake.size(); ++i) {
    for (double d : distances) {
      for (double side : {1.0, -1.0}) {
        const ClosestPoint q = surface.closest(snake.position(i) + side * d * frames[i].inward);
        left += side * score(i, frames[i], q);
      }
    }
  }
  return left >= 0 ? SnakeSide::Left : SnakeSide::Right;
}

/// Evolves each of a relief's snakes in turn by `evolve(k, snake, others)`, those moving
/// outwards (in the relief's holes) first, each given the others as they stand, to keep
/// clear of (EvolutionOptions::obstacles): the contours never cross, and a contour moving in
/// meets the holes' contours on the relief rather than inside the holes.
template <class Evolve>
void evolve_apart(std::vector<SnakeCurve>& snakes, std::span<const SnakeSide> sides,
                  Evolve evolve) {
  std::vector<std::size_t> order(snakes.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_partition(order.begin(), order.end(),
                        [&](std::size_t k) { return sides[k] == SnakeSide::Outside; });
  for (std::size_t k : order) {
    std::vector<SnakeCurve> others;
    for (std::size_t j = 0; j < snakes.size(); ++j) {
      if (j != k) others.push_back(snakes[j]);
    }
    evolve(k, snakes[k], std::span<const SnakeCurve>(others));
  }
}

}  // namespace reliefseg::detail
