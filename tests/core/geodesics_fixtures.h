#pragma once

#include <cmath>
#include <numbers>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg::test {

/// Geodesic distance on a sphere about the origin.
inline double sphere_distance(const Vec3& a, const Vec3& b, double radius) {
  return radius * std::atan2(a.cross(b).norm(), a.dot(b));
}

/// Geodesic distance on a cylinder about the z axis: the plane unrolled.
inline double cylinder_distance(const Vec3& a, const Vec3& b, double radius) {
  double angle = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
  angle = std::remainder(angle, 2 * std::numbers::pi);
  return std::hypot(radius * angle, b.z() - a.z());
}

/// Mean and maximum of |computed - exact| over vertices farther than `skip` from the source,
/// relative to the exact distance.
struct RelativeError {
  double mean = 0, max = 0;
};

}  // namespace reliefseg::test
