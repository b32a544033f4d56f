#pragma once

#include <algorithm>
#include <chrono>
#include <initializer_list>
#include <vector>

#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg::detail {

/// Seconds since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The q-quantile (0-1) of non-empty `values`, which it reorders.
inline double quantile(std::vector<double>& values, double q) {
  const auto at = values.begin() + std::ptrdiff_t(q * double(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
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

}  // namespace reliefseg::detail
