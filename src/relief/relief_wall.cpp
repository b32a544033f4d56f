#include "reliefseg/relief/relief_wall.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "relief_detail.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/relief/contour_region.h"

namespace reliefseg {

namespace {

constexpr double kStep = 0.5;      ///< of the walks across the curves, in edge lengths
constexpr double kPeakDrop = 0.1;  ///< the fall, in h, that ends a peak
constexpr double kMaxDepth = 4;    ///< of the stopping field's rise, in edge lengths
constexpr double kFlat = 0.2;      ///< the height, in h, under which a walk crosses flat surface

/// The walk across the curve from one snaxel: the surface points every kStep edge lengths
/// and their heights over the background (in h, + towards the relief's top).
struct Walk {
  std::vector<ClosestPoint> points;
  std::vector<double> heights;
};

/// The surface walked from `start` along `direction` (kept in each face's plane) for
/// `samples` steps of `step`.
std::vector<ClosestPoint> walk_across(const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                                      const ClosestPoint& start, Vec3 direction, double step,
                                      std::size_t samples) {
  std::vector<ClosestPoint> points{start};
  for (std::size_t k = 1; k < samples; ++k) {
    const ClosestPoint& q = points.back();
    const Vec3 n = face_normal(mesh, q.point.face);
    direction = (direction - direction.dot(n) * n).normalized();
    if (!direction.allFinite()) break;
    points.push_back(surface.closest_near(q.position + step * direction, q.point.face));
  }
  return points;
}

}  // namespace

WallMove move_onto_walls(const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                         const VertexData<Vec3>& normals, const std::vector<SnakeCurve>& contours,
                         std::span<const SnakeSide> sides, double relief_height,
                         double segment_length, const WallOptions& options) {
  const double h = relief_height;
  if (!(h > 0)) throw InvalidInput(fmt::format("relief height {} is not positive", h));
  if (!(segment_length > 0)) {
    throw InvalidInput(fmt::format("segment length {} is not positive", segment_length));
  }
  if (!(options.reach >= 0) || !(options.level > 0) || options.window < 0 || !(options.halo >= 0)) {
    throw InvalidInput(
        "the wall's reach, halo and window must not be negative, its level positive");
  }
  if (sides.size() != contours.size()) {
    throw InvalidInput(fmt::format("{} sides for {} contours", sides.size(), contours.size()));
  }
  WallMove result{.curves = contours, .changed = std::vector<bool>(contours.size(), false)};
  for (const SnakeCurve& contour : contours) result.snaxels += contour.size();
  if (options.reach == 0) return result;
  const double edge = mean_edge_length(mesh), step = kStep * edge;
  const auto samples = std::size_t(std::floor(options.reach * h / step)) + 1;

  // Every snaxel, its frame and the ball round it.
  struct At {
    std::size_t contour, snaxel;
  };
  std::vector<At> at;
  std::vector<std::vector<SnaxelFrame>> frames;
  for (std::size_t k = 0; k < contours.size(); ++k) {
    frames.push_back(snaxel_frames(contours[k], mesh, normals, sides[k]));
    for (std::size_t i = 0; i < contours[k].size(); ++i) at.push_back({k, i});
  }
  std::vector<Vertex> centres;
  for (const At& a : at)
    centres.push_back(nearest_vertex(mesh, contours[a.contour].snaxels[a.snaxel].point));
  const detail::ContourBalls balls(mesh, contours, sides, centres, h);

  // The walks, with heights over each snaxel's background plane.
  std::vector<std::optional<Walk>> walks(at.size());
#pragma omp parallel for schedule(dynamic, 16)
  for (std::size_t j = 0; j < at.size(); ++j) {
    const SnaxelFrame& frame = frames[at[j].contour][at[j].snaxel];
    if (frame.inward.isZero()) continue;
    const std::vector<Vertex> background = balls.background(j);
    if (background.empty()) continue;
    const detail::Plane plane = detail::mean_normal_plane(mesh, background, normals);
    Walk walk{.points = walk_across(mesh, surface, contours[at[j].contour].snaxels[at[j].snaxel],
                                    frame.inward, step, samples)};
    for (const ClosestPoint& q : walk.points) walk.heights.push_back(plane.offset(q.position) / h);
    walks[j] = std::move(walk);
  }
  double sum = 0;  // its sign is the relief's: an engraving's walks go down
  for (const std::optional<Walk>& walk : walks) {
    if (walk)
      for (double z : walk->heights) sum += z;
  }
  const double sign = sum < 0 ? -1 : 1;

  // Per snaxel: whether it is off the wall, and where its walk reaches the level.
  std::vector<bool> off(at.size(), false);
  std::vector<std::optional<std::size_t>> reaches(at.size());
  std::vector<double> on_wall;  // the distances at which the snaxels on the wall reach it
  for (std::size_t j = 0; j < at.size(); ++j) {
    if (!walks[j]) continue;
    double peak = -std::numeric_limits<double>::infinity();
    bool peaked = false;
    const std::vector<double>& heights = walks[j]->heights;
    for (std::size_t s = 0; s < heights.size(); ++s) {
      const double z = sign * heights[s];
      if (!reaches[j] && z >= options.level) reaches[j] = s;
      if (!peaked) {
        peaked = z < peak - kPeakDrop;
        peak = std::max(peak, z);
      }
    }
    off[j] = peak < options.level;
    if (!off[j] && reaches[j]) on_wall.push_back(double(*reaches[j]));
  }
  result.off_wall = std::size_t(std::count(off.begin(), off.end(), true));
  if (on_wall.empty()) return result;
  const double median = detail::quantile(on_wall, 0.5);

  // The moves, in walk steps.
  std::vector<double> moves(at.size(), 0.0);
  for (std::size_t j = 0; j < at.size(); ++j) {
    if (off[j] && reaches[j]) moves[j] = std::max(0.0, double(*reaches[j]) - median);
    // A snaxel on the wall whose walk crosses flat surface to it for more than `halo` edge
    // lengths beyond the median: a flat stretch of the classifier's halo that the
    // optimisation's attraction did not cross.
    if (options.halo > 0 && !off[j] && reaches[j] &&
        double(*reaches[j]) - median > options.halo / kStep) {
      const auto until = std::size_t(double(*reaches[j]) - median);
      const std::vector<double>& heights = walks[j]->heights;
      if (std::all_of(heights.begin(), heights.begin() + std::ptrdiff_t(until) + 1,
                      [&](double z) { return sign * z < kFlat; })) {
        moves[j] = double(*reaches[j]) - median;
      }
    }
  }
  // The surface the walks of the snaxels sent on cross to the foot (their moves
  // median-filtered along each curve).
  const int window = options.window;
  std::vector<Vertex> crossed;
  std::vector<std::size_t> sent(contours.size(), 0);  // per contour, the snaxels sent on
  std::size_t first = 0;  // the index in `at` of the current contour's first snaxel
  for (std::size_t k = 0; k < contours.size(); ++k) {
    const auto n = std::ptrdiff_t(contours[k].size());
    std::vector<double> near;
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const std::size_t j = first + std::size_t(i);
      if (moves[j] == 0) continue;
      near.clear();
      for (std::ptrdiff_t d = -window; d <= window; ++d) {
        const std::ptrdiff_t other = contours[k].closed
                                         ? ((i + d) % n + n) % n
                                         : std::clamp<std::ptrdiff_t>(i + d, 0, n - 1);
        near.push_back(moves[first + std::size_t(other)]);
      }
      std::nth_element(near.begin(), near.begin() + window, near.end());
      const auto steps = std::size_t(std::lround(std::min(near[std::size_t(window)], moves[j])));
      if (steps == 0) continue;
      for (std::size_t s = 0; s <= steps; ++s) {
        crossed.push_back(nearest_vertex(mesh, walks[j]->points[s].point));
      }
      ++sent[k];
      result.changed[k] = true;
    }
    first += contours[k].size();
  }
  if (std::count(result.changed.begin(), result.changed.end(), true) == 0) return result;
  // Where the contours may go: at and beyond them, and that surface, widened by an edge
  // length so that the walks of neighbouring snaxels cover it.
  const VertexData<double> side = signed_contour_distance(mesh, contours, sides);
  std::vector<bool> open(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) open[v.idx()] = side[v] <= 0.5 * edge;
  BoundedDijkstra dijkstra(mesh);
  for (const Reached& r : dijkstra.run(crossed, edge)) open[r.vertex.idx()] = true;

  // The contours with a snaxel sent on evolve into the open surface and stop at its edge, as
  // the coarse phase does at the classification's (relief/relief_boundary.h; here the
  // deflation is 2, to carry them down the narrow strips the walks open against the tension);
  // the evolution keeps them simple and apart. The field does not level off past the edge
  // (-0.5 on the open surface, 0.5 plus the depth in edge lengths beyond it, up to
  // kMaxDepth), so that a snaxel the internal terms pull over the edge is not carried on.
  TensionEnergy tension(1);
  BendingEnergy bending(0.3);
  DeflationEnergy deflation(2);
  VertexData<double> field(mesh.n_vertices(), 0.5 + kMaxDepth);
  std::vector<Vertex> open_vertices;
  for (Vertex v : mesh.vertices()) {
    if (open[v.idx()]) field[v] = -0.5, open_vertices.push_back(v);
  }
  for (const Reached& r : dijkstra.run(open_vertices, kMaxDepth * edge)) {
    if (!open[r.vertex.idx()]) field[r.vertex] = 0.5 + r.distance / edge;
  }
  FieldEnergy feature(3, mesh, field);
  const std::vector<EnergyTerm*> terms{&tension, &bending, &deflation, &feature};
  for (std::size_t k = 0; k < contours.size(); ++k) {
    if (result.changed[k]) result.curves[k] = resample(surface, contours[k], segment_length);
  }
  detail::evolve_apart(
      result.curves, sides,
      [&](std::size_t k, SnakeCurve& snake, std::span<const SnakeCurve> others) {
        if (!result.changed[k]) return;
        evolve_snake(snake, mesh, surface, normals, terms,
                     {.segment_length = segment_length, .side = sides[k], .obstacles = others});
        // The move goes into the relief's side: a contour that ran out by more than h
        // anywhere (where a sharp tip turns the inward direction round) is put back.
        for (const ClosestPoint& s : snake.snaxels) {
          if (interpolate(mesh, side, s.point) < -h) {
            snake = contours[k];
            result.changed[k] = false;
            return;
          }
        }
        result.moved += sent[k];
      });
  return result;
}

}  // namespace reliefseg
