#include "iso_contours.h"

#include <array>
#include <cmath>
#include <unordered_map>

namespace reliefseg::synth_detail {

std::vector<Polyline2d> iso_contours(const std::function<double(const Vec2&)>& f, double width,
                                     double height, double cell) {
  const int nx = std::max(1, int(std::ceil(width / cell))),
            ny = std::max(1, int(std::ceil(height / cell)));
  const double dx = width / nx, dy = height / ny;
  std::vector<double> value(std::size_t(nx + 1) * (ny + 1));
  auto at = [&](int i, int j) -> double& { return value[std::size_t(j) * (nx + 1) + i]; };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      at(i, j) = f(Vec2(i * dx, j * dy));
      if (at(i, j) == 0) at(i, j) = 1e-12;  // keep the level set off the grid nodes
    }
  }
  // Crossing points are keyed by their grid edge: horizontal edges first, then vertical ones.
  auto h_edge = [&](int i, int j) { return std::int64_t(j) * nx + i; };
  auto v_edge = [&](int i, int j) {
    return std::int64_t(nx) * (ny + 1) + std::int64_t(j) * (nx + 1) + i;
  };
  auto crossing = [&](std::int64_t edge) {
    int i, j;
    Vec2 a, b;
    double fa, fb;
    if (edge < std::int64_t(nx) * (ny + 1)) {
      i = int(edge % nx), j = int(edge / nx);
      a = {i * dx, j * dy}, b = {(i + 1) * dx, j * dy}, fa = at(i, j), fb = at(i + 1, j);
    } else {
      const std::int64_t e = edge - std::int64_t(nx) * (ny + 1);
      i = int(e % (nx + 1)), j = int(e / (nx + 1));
      a = {i * dx, j * dy}, b = {i * dx, (j + 1) * dy}, fa = at(i, j), fb = at(i, j + 1);
    }
    return Vec2(a + (fa / (fa - fb)) * (b - a));
  };
  std::unordered_map<std::int64_t, std::array<std::int64_t, 2>> links;  // edge -> its neighbours
  auto link = [&](std::int64_t a, std::int64_t b) {
    for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
      auto [it, inserted] = links.try_emplace(x, std::array<std::int64_t, 2>{-1, -1});
      it->second[it->second[0] < 0 ? 0 : 1] = y;
    }
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      // Cell edges counter-clockwise from the bottom: 0 bottom, 1 right, 2 top, 3 left.
      const std::array<std::int64_t, 4> edge = {h_edge(i, j), v_edge(i + 1, j), h_edge(i, j + 1),
                                                v_edge(i, j)};
      const std::array<double, 4> corner = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      std::vector<int> cut;
      for (int k = 0; k < 4; ++k) {
        if ((corner[k] < 0) != (corner[(k + 1) % 4] < 0)) cut.push_back(k);
      }
      if (cut.size() == 2) {
        link(edge[cut[0]], edge[cut[1]]);
      } else if (cut.size() == 4) {
        // A saddle: pair the crossings so the centre's side stays connected.
        const double centre = 0.25 * (corner[0] + corner[1] + corner[2] + corner[3]);
        const bool joined = (centre < 0) == (corner[0] < 0);
        link(edge[0], edge[joined ? 1 : 3]);
        link(edge[2], edge[joined ? 3 : 1]);
      }
    }
  }
  std::vector<Polyline2d> result;
  std::unordered_map<std::int64_t, bool> used;
  auto walk = [&](std::int64_t start, bool closed) {
    Polyline2d line;
    line.closed = closed;
    std::int64_t previous = -1, current = start;
    while (current >= 0 && !used[current]) {
      used[current] = true;
      line.points.push_back(crossing(current));
      const auto& next = links.at(current);
      const std::int64_t n = next[0] != previous ? next[0] : next[1];
      previous = current;
      current = n;
    }
    result.push_back(std::move(line));
  };
  for (const auto& [edge, next] : links) {  // open curves start at an end
    if (!used[edge] && (next[0] < 0 || next[1] < 0)) walk(edge, false);
  }
  for (const auto& [edge, next] : links) {
    if (!used[edge]) walk(edge, true);
  }
  return result;
}

bool goes_round_a_hole(const Polyline2d& line, const std::function<double(const Vec2&)>& f,
                       double cell) {
  if (!line.closed || line.points.empty()) return false;
  const Vec2 left = *std::min_element(line.points.begin(), line.points.end(),
                                      [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  return f(left - Vec2(cell, 0)) < 0;
}

double enclosed_area(const Polyline2d& line) {
  double twice = 0;
  for (std::size_t i = 0; i < line.points.size(); ++i) {
    const Vec2 &a = line.points[i], &b = line.points[(i + 1) % line.points.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return std::abs(twice) / 2;
}

std::vector<Vec2> resample(const Polyline2d& line, std::size_t count) {
  std::vector<Vec2> points = line.points;
  if (line.closed) points.push_back(points.front());
  std::vector<double> length(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
    length[i] = length[i - 1] + (points[i] - points[i - 1]).norm();
  std::vector<Vec2> result;
  const std::size_t steps = line.closed ? count : count - 1;
  std::size_t k = 0;
  for (std::size_t s = 0; s < count; ++s) {
    const double target = length.back() * double(s) / double(steps);
    while (k + 2 < points.size() && length[k + 1] < target) ++k;
    const double span = length[k + 1] - length[k];
    const double t = span > 0 ? (target - length[k]) / span : 0;
    result.push_back(points[k] + std::clamp(t, 0.0, 1.0) * (points[k + 1] - points[k]));
  }
  return result;
}

}  // namespace reliefseg::synth_detail
