#pragma once

#include <functional>
#include <vector>

#include "shapes.h"

namespace reliefseg::synth_detail {

struct Polyline2d {
  bool closed = true;
  std::vector<Vec2> points;
};

/// The level set f = 0 over [0, width] x [0, height] by marching squares on a grid of the given
/// cell size, chained into polylines: closed loops, or open curves ending on the border.
std::vector<Polyline2d> iso_contours(const std::function<double(const Vec2&)>& f, double width,
                                     double height, double cell);

/// Whether a closed iso-line of f goes round a hole of the region f < 0: f is negative one cell
/// beyond its leftmost point.
bool goes_round_a_hole(const Polyline2d& line, const std::function<double(const Vec2&)>& f,
                       double cell);

/// The area a closed polyline encloses.
double enclosed_area(const Polyline2d& line);

/// `count` points evenly spaced by arc length along the polyline (the last point of an open
/// polyline included).
std::vector<Vec2> resample(const Polyline2d& line, std::size_t count);

}  // namespace reliefseg::synth_detail
