#include "reliefseg/eval/boundary_distance.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include "reliefseg/core/errors.h"
#include "reliefseg/core/kd_tree.h"

namespace reliefseg {

namespace {

struct Segment {
  Vec3 a, b;
};

std::vector<Segment> segments_of(const std::vector<Curve>& curves) {
  std::vector<Segment> segments;
  for (const Curve& c : curves) {
    for (std::size_t i = 0; i + 1 < c.points.size(); ++i)
      segments.push_back({c.points[i], c.points[i + 1]});
    if (c.closed && c.points.size() > 2) segments.push_back({c.points.back(), c.points.front()});
    if (c.points.size() == 1) segments.push_back({c.points[0], c.points[0]});
  }
  return segments;
}

/// The most samples a curve set may take: a point far off the rest (a coordinate typed wrong)
/// would otherwise make billions.
constexpr double kMaxSamples = 1e7;

std::vector<Vec3> samples_of(const std::vector<Segment>& segments, double spacing) {
  double total = 0;
  for (const Segment& s : segments) total += std::ceil((s.b - s.a).norm() / spacing);
  if (!(total <= kMaxSamples)) {
    throw InvalidInput(fmt::format(
        "the curves are {:.3g} sample spacings long, more than {:g}: a point lies far off the "
        "others",
        total, kMaxSamples));
  }
  std::vector<Vec3> samples;
  for (const Segment& s : segments) {
    const int n = std::max(1, int(std::ceil((s.b - s.a).norm() / spacing)));
    for (int k = 0; k < n; ++k) samples.push_back(s.a + (double(k) / n) * (s.b - s.a));
  }
  return samples;
}

double to_segment(const Vec3& p, const Segment& s) {
  const Vec3 ab = s.b - s.a;
  const double length = ab.squaredNorm();
  const double t = length > 0 ? std::clamp((p - s.a).dot(ab) / length, 0.0, 1.0) : 0.0;
  return (p - (s.a + t * ab)).norm();
}

/// Distance from each of `from` to the nearest segment of `to`: a kd-tree over the segments'
/// samples finds the nearest sample, and every segment with a sample within that distance plus
/// one spacing is measured exactly.
DirectedDistance directed(const std::vector<Vec3>& from, const std::vector<Segment>& to,
                          double spacing, double unit) {
  std::vector<Vec3> samples;
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < to.size(); ++i) {
    const std::vector<Vec3> s = samples_of({to[i]}, spacing);
    samples.insert(samples.end(), s.begin(), s.end());
    owner.insert(owner.end(), s.size(), i);
    samples.push_back(to[i].b);
    owner.push_back(i);
  }
  const VertexKdTree tree(samples);
  std::vector<double> distances;
  distances.reserve(from.size());
  for (const Vec3& p : from) {
    const double nearest = tree.nearest(p).distance;
    double best = nearest;
    for (const Neighbour& n : tree.within_radius(p, nearest + spacing)) {
      best = std::min(best, to_segment(p, to[owner[n.vertex.idx()]]));
    }
    distances.push_back(best / unit);
  }
  DirectedDistance d;
  for (double x : distances) d.mean += x;
  d.mean /= double(distances.size());
  const std::size_t k =
      std::min(distances.size() - 1, std::size_t(std::ceil(0.95 * double(distances.size()))) - 1);
  std::nth_element(distances.begin(), distances.begin() + std::ptrdiff_t(k), distances.end());
  d.p95 = distances[k];
  return d;
}

}  // namespace

BoundaryDistance boundary_distance(const std::vector<Curve>& predicted,
                                   const std::vector<Curve>& truth, double spacing, double unit) {
  if (!(spacing > 0) || !(unit > 0))
    throw InvalidInput("boundary distance: spacing and unit must be positive");
  const std::vector<Segment> p = segments_of(predicted), t = segments_of(truth);
  if (p.empty()) throw InvalidInput("boundary distance: the predicted boundary is empty");
  if (t.empty()) throw InvalidInput("boundary distance: the true boundary is empty");
  return {directed(samples_of(p, spacing), t, spacing, unit),
          directed(samples_of(t, spacing), p, spacing, unit)};
}

}  // namespace reliefseg
