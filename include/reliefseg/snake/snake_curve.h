#pragma once

#include <vector>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/closest_point.h"

namespace reliefseg {

/// A snake (paper 000 §4.3): an ordered list of snaxels, each a point on the surface, joined by
/// straight segments; closed or open.
struct SnakeCurve {
  bool closed = true;
  std::vector<ClosestPoint> snaxels;

  std::size_t size() const { return snaxels.size(); }
  const Vec3& position(std::size_t i) const { return snaxels[i].position; }
  /// Neighbours of snaxel i along the curve; an open curve's ends are their own outer neighbour.
  std::size_t previous(std::size_t i) const { return i > 0 ? i - 1 : (closed ? size() - 1 : 0); }
  std::size_t next(std::size_t i) const {
    return i + 1 < size() ? i + 1 : (closed ? 0 : size() - 1);
  }
};

/// Total length of the segments, model units.
double curve_length(const SnakeCurve& curve);

/// The user's points snapped to the surface and joined by shortest paths along mesh edges
/// (core/dijkstra.h) between consecutive points (and from the last to the first when closed),
/// then resampled to `segment_length` (paper 000 §4.3.1: the initial contour). An open curve's
/// ends are first moved to the nearest points of the mesh's border, where they slide.
/// \throw InvalidInput as check_curves (core/annotations.h), if consecutive points are not
///        connected on the mesh, or if segment_length is not positive.
SnakeCurve initial_snake(const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                         const Curve& curve, double segment_length);

/// Equal arc-length resampling at about `segment_length` (at least 3 snaxels closed, 2 open;
/// an open curve keeps its ends), each new snaxel projected back onto the surface.
SnakeCurve resample(const ClosestPointQuery& surface, const SnakeCurve& curve,
                    double segment_length);

/// The snaxel positions as a 3D polyline (the contour.json format).
Curve to_curve(const SnakeCurve& snake);

}  // namespace reliefseg
