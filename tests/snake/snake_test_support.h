#pragma once

#include <cmath>
#include <numbers>

#include "reliefseg/core/annotations.h"

namespace reliefseg::test {

/// A circle of `points` points in the plane z = 0 about (cx, cy), counter-clockwise seen from +z.
inline Curve circle(double cx, double cy, double radius, int points) {
  Curve curve{.closed = true};
  for (int k = 0; k < points; ++k) {
    const double a = 2 * std::numbers::pi * k / points;
    curve.points.push_back(Vec3(cx + radius * std::cos(a), cy + radius * std::sin(a), 0));
  }
  return curve;
}

}  // namespace reliefseg::test
