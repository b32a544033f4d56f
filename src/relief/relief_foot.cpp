#include "reliefseg/relief/relief_foot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "relief_detail.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

namespace {

constexpr double kBin = 0.2;            ///< width of the cross-section's bins, in edge lengths
constexpr double kGrid = 0.025;         ///< spacing of the onsets tried, in edge lengths
constexpr std::size_t kMinBinSize = 5;  ///< vertices a bin needs to count
constexpr std::size_t kMinBins = 8;     ///< bins the fit needs
constexpr std::size_t kSnaxels = 64;    ///< sampled per contour, at most
constexpr double kMinRise = 0.05;       ///< the fitted rise that counts as a wall, in h

struct ProfilePoint {
  double d;  ///< edge lengths, + beyond the contours
  double z;  ///< h
};

/// The onset d0 of the least-squares hinge z = c + a max(0, d0 - d) with a > 0, and its rise
/// at the profile's inner end; rise 0 if no onset gives a > 0.
struct Hinge {
  double onset = 0, rise = 0;
};

Hinge fit_hinge(const std::vector<ProfilePoint>& profile, double inner, double outer) {
  Hinge best;
  double best_residual = std::numeric_limits<double>::infinity();
  const double n = double(profile.size());
  const auto steps = int(std::lround((inner + outer) / kGrid));
  for (int step = 0; step <= steps; ++step) {
    const double d0 = -inner + step * kGrid;
    double sx = 0, sxx = 0, sz = 0, sxz = 0;
    for (const ProfilePoint& p : profile) {
      const double x = std::max(0.0, d0 - p.d);
      sx += x, sxx += x * x, sz += p.z, sxz += x * p.z;
    }
    const double det = n * sxx - sx * sx;
    if (!(det > 1e-12)) continue;
    const double a = (n * sxz - sx * sz) / det, c = (sz - a * sx) / n;
    if (!(a > 0)) continue;
    double residual = 0;
    for (const ProfilePoint& p : profile) {
      const double r = p.z - c - a * std::max(0.0, d0 - p.d);
      residual += r * r;
    }
    if (residual < best_residual) {
      best_residual = residual;
      best = {.onset = d0, .rise = a * (d0 + inner)};
    }
  }
  return best;
}

}  // namespace

FootEstimate estimate_foot(const SurfaceContext& at, std::span<const Contour> contours,
                           double relief_height, const FootOptions& options) {
  const SurfaceMesh& mesh = at.mesh;
  const double h = relief_height;
  if (!(h > 0)) throw InvalidInput(fmt::format("relief height {} is not positive", h));
  if (!(options.inner >= 0) || !(options.outer >= 0) || !(options.max_shift >= 0)) {
    throw InvalidInput("the foot's profile extents and largest shift must not be negative");
  }
  FootEstimate estimate;
  if (options.max_shift == 0) return estimate;
  const double edge = at.edge;
  const double inner = options.inner, outer = options.outer;
  // The balls round the sampled snaxels, and the signed distance at the vertices they hold.
  std::vector<Vertex> centres;
  for (const Contour& contour : contours) {
    const SnakeCurve& curve = contour.curve;
    const std::size_t stride = std::max<std::size_t>(1, curve.size() / kSnaxels);
    for (std::size_t k = 0; k < curve.size(); k += stride) {
      centres.push_back(nearest_vertex(mesh, curve.snaxels[k].point));
    }
  }
  const detail::ContourBalls balls(mesh, contours, centres, h);
  const auto bins = std::size_t(std::lround((inner + outer) / kBin));
  std::vector<std::vector<double>> heights(bins);
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const std::vector<Vertex> background = balls.background(i);
    if (background.empty()) continue;
    const detail::Plane plane = detail::mean_normal_plane(mesh, background, at.normals);
    for (Vertex v : balls.ball(i)) {
      const double bin = std::floor((-balls.distance(v) / edge + inner) / kBin);
      if (bin >= 0 && bin < double(bins)) {
        heights[std::size_t(bin)].push_back(plane.offset(mesh.position(v)) / h);
      }
    }
  }
  std::vector<ProfilePoint> profile;
  double inside = 0;  // the sum of the medians on the relief's side: its sign is the relief's
  for (std::size_t b = 0; b < bins; ++b) {
    if (heights[b].size() < kMinBinSize) continue;
    const ProfilePoint p{(double(b) + 0.5) * kBin - inner, detail::quantile(heights[b], 0.5)};
    if (p.d < 0) inside += p.z;
    profile.push_back(p);
  }
  estimate.profile_bins = profile.size();
  if (profile.size() < kMinBins) return estimate;
  if (inside < 0) {  // an engraving: its wall falls from the background
    for (ProfilePoint& p : profile) p.z = -p.z;
  }
  const Hinge hinge = fit_hinge(profile, inner, outer);
  if (!(hinge.rise >= kMinRise)) return estimate;
  estimate.onset = hinge.onset * edge;
  estimate.shift = std::clamp(hinge.onset, 0.0, options.max_shift) * edge;
  return estimate;
}

std::vector<Contour> move_across(const SurfaceContext& at, std::span<const Contour> contours,
                                 double distance) {
  if (!(distance >= 0)) throw InvalidInput(fmt::format("distance {} is negative", distance));
  std::vector<Contour> moved;
  for (const Contour& contour : contours) {
    const SnakeCurve& curve = contour.curve;
    const std::vector<SnaxelFrame> frames = snaxel_frames(curve, at.mesh, at.normals, contour.side);
    SnakeCurve out = curve;
    for (std::size_t i = 0; i < curve.size(); ++i) {
      double step = distance;
      const std::size_t before = curve.previous(i), after = curve.next(i);
      if (before != i && after != i) {
        const Vec3 &a = curve.position(before), &b = curve.position(i), &c = curve.position(after);
        // Bending towards the background: keep within half the circumradius of a, b, c.
        if ((0.5 * (a + c) - b).dot(frames[i].inward) < 0) {
          const double twice_area = (b - a).cross(c - a).norm();
          if (twice_area > 0) {
            const double radius =
                (b - a).norm() * (c - b).norm() * (a - c).norm() / (2 * twice_area);
            step = std::min(step, 0.5 * radius);
          }
        }
      }
      out.snaxels[i] = at.surface.closest_near(curve.position(i) - step * frames[i].inward,
                                               curve.snaxels[i].point.face);
    }
    moved.push_back({resample(at.surface, out, at.edge), contour.side});
  }
  return moved;
}

}  // namespace reliefseg
