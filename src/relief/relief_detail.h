#pragma once

#include <algorithm>
#include <initializer_list>
#include <vector>

#include "../core/detail/statistics.h"
#include "../core/detail/timing.h"
#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg::detail {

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
