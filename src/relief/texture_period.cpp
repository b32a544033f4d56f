#include "reliefseg/relief/texture_period.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "relief_detail.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/texture/neighbourhoods.h"

namespace reliefseg {

namespace {

constexpr std::size_t kMinSpotVertices = 30;
constexpr int kBins = 128;              ///< over the largest pair distance
constexpr double kUsable = 0.8;         ///< of it: beyond, few pairs and only across the spot
constexpr std::size_t kMinPairs = 20;   ///< in a bin that counts
constexpr int kSmooth = 2;              ///< bins each side in the moving average
constexpr int kPeakHalfWidth = 4;       ///< bins each side a maximum must top
constexpr double kDip = 0.85;           ///< a maximum is real if S falls below this after it
constexpr double kPlateau = 0.9;        ///< of the largest S: the stochastic texture's lag
constexpr double kLagPerPeriod = 0.61;  ///< first minimum of J0(2 pi d / P): d = 3.83 / 2 pi P
/// The shortest lag, in mean edge lengths: a period needs about 4 edges to be sampled, and
/// below it the scanner noise and the sampling make S wiggle.
constexpr double kMinLagEdges = 2;

/// The connected groups of `marked` vertices (through mesh edges between them).
std::vector<std::vector<Vertex>> groups_of(const SurfaceMesh& mesh,
                                           std::span<const Vertex> marked) {
  std::vector<char> state(mesh.n_vertices(), 0);  // 1 marked, 2 grouped
  for (Vertex v : marked) {
    if (!v.is_valid() || v.idx() >= mesh.n_vertices()) {
      throw InvalidInput(fmt::format("background spot vertex {} out of range (the mesh has {})",
                                     v.idx(), mesh.n_vertices()));
    }
    state[v.idx()] = 1;
  }
  std::vector<std::vector<Vertex>> groups;
  for (Vertex seed : marked) {
    if (state[seed.idx()] != 1) continue;
    std::vector<Vertex>& group = groups.emplace_back();
    state[seed.idx()] = 2;
    group.push_back(seed);
    for (std::size_t i = 0; i < group.size(); ++i) {
      for (Halfedge h : mesh.outgoing_halfedges(group[i])) {
        const Vertex w = mesh.to_vertex(h);
        if (state[w.idx()] != 1) continue;
        state[w.idx()] = 2;
        group.push_back(w);
      }
    }
  }
  return groups;
}

/// A sample of a spot's vertices: in-plane coordinates and heights over its quadric.
struct SpotSample {
  std::vector<Eigen::Vector2d> xy;
  std::vector<double> z;
};

SpotSample sample_spot(const SurfaceMesh& mesh, const std::vector<Vertex>& spot,
                       std::size_t samples, std::mt19937_64& random) {
  const detail::Quadric quadric(mesh, spot);
  std::vector<Vertex> order = spot;
  std::shuffle(order.begin(), order.end(), random);
  order.resize(std::min(order.size(), samples));
  SpotSample s;
  for (Vertex v : order) {
    s.xy.push_back(quadric.xy(mesh.position(v)));
    s.z.push_back(quadric.height(mesh.position(v)));
  }
  return s;
}

/// The period on spots given as vertex lists (estimate_texture_period's measure).
TexturePeriod period_on_spots(const SurfaceMesh& mesh, std::span<const std::vector<Vertex>> groups,
                              const TexturePeriodOptions& options) {
  if (options.samples_per_spot < 2) {
    throw InvalidInput("the texture period needs at least 2 samples per spot");
  }
  TexturePeriod result;
  std::mt19937_64 random(options.seed);
  std::vector<SpotSample> spots;
  std::vector<Vertex> background;
  for (const std::vector<Vertex>& group : groups) {
    background.insert(background.end(), group.begin(), group.end());
    if (group.size() < kMinSpotVertices) continue;
    spots.push_back(sample_spot(mesh, group, options.samples_per_spot, random));
  }
  result.spots = spots.size();
  // Every pair's in-plane distance and squared height difference, then S(d) in kBins bins of
  // the largest distance, none narrower than a quarter edge.
  std::vector<std::pair<double, double>> pairs;
  for (const SpotSample& s : spots) {
    for (std::size_t i = 0; i < s.xy.size(); ++i) {
      for (std::size_t j = i + 1; j < s.xy.size(); ++j) {
        const double d = (s.xy[i] - s.xy[j]).norm(), dz = s.z[i] - s.z[j];
        pairs.emplace_back(d, dz * dz);
        result.spot_diameter = std::max(result.spot_diameter, d);
      }
    }
  }
  result.pairs = pairs.size();
  if (!(result.spot_diameter > 0)) return result;
  const double edge = mean_edge_length(mesh, background);
  const double width = std::max(result.spot_diameter / kBins, edge / 4);
  std::vector<double> sum(kBins, 0);
  std::vector<std::size_t> count(kBins, 0);
  for (const auto& [d, square] : pairs) {
    const auto bin = std::size_t(std::min(kBins - 1, int(d / width)));
    sum[bin] += square;
    ++count[bin];
  }
  const int usable = std::min(kBins, int(kUsable * result.spot_diameter / width));
  const int first = int(kMinLagEdges * edge / width);
  if (usable < first + 2) return result;                // spots too small to show a lag of 2 edges
  std::vector<double> smooth(std::size_t(usable), -1);  // -1: too few pairs
  for (int b = 0; b < usable; ++b) {
    double total = 0;
    std::size_t pairs = 0;
    for (int k = std::max(0, b - kSmooth); k <= std::min(usable - 1, b + kSmooth); ++k) {
      total += sum[std::size_t(k)];
      pairs += count[std::size_t(k)];
    }
    if (pairs >= kMinPairs) smooth[std::size_t(b)] = total / double(pairs);
  }
  const auto at = [&](int b) { return smooth[std::size_t(b)]; };
  // The first maximum that tops its neighbourhood and that S dips below kDip of after.
  for (int b = first; b < usable - 1 && !result.peaked; ++b) {
    if (at(b) <= 0) continue;
    bool top = true;
    for (int k = std::max(0, b - kPeakHalfWidth); k <= std::min(usable - 1, b + kPeakHalfWidth);
         ++k) {
      top = top && at(k) <= at(b);
    }
    if (!top) continue;
    for (int k = b + 1; k < usable && at(k) <= at(b); ++k) {
      if (at(k) >= 0 && at(k) < kDip * at(b)) {
        result.peaked = true;
        result.lag = (b + 0.5) * width;
        break;
      }
    }
  }
  if (!result.peaked) {
    const double largest = *std::max_element(smooth.begin(), smooth.end());
    if (!(largest > 0)) return result;
    int b = first;
    while (b < usable - 1 && at(b) < kPlateau * largest) ++b;
    result.lag = (b + 0.5) * width;
  }
  result.period = result.lag / kLagPerPeriod;
  return result;
}

}  // namespace

TexturePeriod estimate_texture_period(const SurfaceMesh& mesh, std::span<const Vertex> background,
                                      const TexturePeriodOptions& options) {
  return period_on_spots(mesh, groups_of(mesh, background), options);
}

TexturePeriod texture_period_beside(const SurfaceContext& at, std::span<const Curve> contours,
                                    const TexturePeriodOptions& options) {
  constexpr int kDiscs = BallCollector::kBatch;  // a contour's discs, in one traversal
  constexpr double kLargest = 1.0 / 10;          // the largest discs' radius, of the length
  constexpr double kSpan = 5;                    // periods a reading's spots must span
  check_curves(at.surface, std::vector<Curve>(contours.begin(), contours.end()));
  std::vector<SnakeCurve> closed;
  for (const Curve& c : contours) {
    if (!c.closed) continue;
    SnakeCurve snake;
    for (const Vec3& p : c.points) snake.snaxels.push_back(at.surface.closest(p));
    closed.push_back(resample(at.surface, snake, 2 * at.edge));
  }
  if (closed.empty()) return {};
  const std::vector<bool> holes = hole_contours(at, closed);
  std::vector<Contour> sided;
  for (std::size_t k = 0; k < closed.size(); ++k) {
    sided.push_back({closed[k], holes[k] ? SnakeSide::Outside : SnakeSide::Enclosed});
  }
  // Every contour's discs at six radii, smallest first: a collector of radius R gives balls
  // R/4, R/2 and R from one traversal, so one of an eighth of the largest radius and one of it.
  std::array<std::vector<std::vector<Vertex>>, 6> scales;
  for (std::size_t k = 0; k < closed.size(); ++k) {
    if (holes[k]) continue;  // a hole's background is hemmed in by the relief's walls
    const SnakeCurve& c = closed[k];
    const double length = curve_length(c);
    std::vector<Vertex> centres;
    double along = 0;
    for (std::size_t i = 0; i < c.size() && int(centres.size()) < kDiscs; ++i) {
      if (along >= double(centres.size()) * length / kDiscs) {
        centres.push_back(nearest_vertex(at.mesh, c.snaxels[i].point));
      }
      along += (c.position(c.next(i)) - c.position(i)).norm();
    }
    for (const std::size_t collector : {0, 1}) {
      BallCollector discs(at.mesh, Neighbourhood::Euclidean,
                          kLargest * length / (collector == 0 ? 8 : 1));
      discs.collect(centres);
      for (const Balls& disc : discs.balls()) {
        for (int ball = 0; ball < 3; ++ball) {
          scales[3 * collector + std::size_t(ball)].emplace_back(disc.ball(ball).begin(),
                                                                 disc.ball(ball).end());
        }
      }
    }
  }
  // Per scale, the side of the contours its discs' new vertices lie on (0 not yet known, 1
  // background, 2 the relief's), then the reading on the discs' background, each a spot.
  std::vector<char> side(at.mesh.n_vertices(), 0);
  for (std::vector<std::vector<Vertex>>& discs : scales) {
    std::vector<Vertex> unknown;
    for (const std::vector<Vertex>& disc : discs) {
      for (Vertex v : disc) {
        if (side[v.idx()] == 0) side[v.idx()] = 1, unknown.push_back(v);
      }
    }
    const std::vector<double> distance = signed_contour_distance(at.mesh, sided, unknown);
    for (std::size_t i = 0; i < unknown.size(); ++i) {
      if (distance[i] >= 0) side[unknown[i].idx()] = 2;
    }
    for (std::vector<Vertex>& disc : discs) {
      std::erase_if(disc, [&](Vertex v) { return side[v.idx()] == 2; });
    }
    const TexturePeriod period = period_on_spots(at.mesh, discs, options);
    if (period.peaked && period.spot_diameter >= kSpan * period.period) return period;
  }
  return {};
}

}  // namespace reliefseg
