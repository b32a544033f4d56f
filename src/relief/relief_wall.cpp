#include "reliefseg/relief/relief_wall.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "detail/parallel.h"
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

/// The steps of move_onto_walls over one set of contours.
class WallMover {
 public:
  WallMover(const SurfaceContext& at, std::span<const Contour> contours, double h, double halo,
            const WallOptions& options)
      : at_(at), contours_(contours), h_(h), halo_(halo), options_(options) {
    result_.contours.assign(contours.begin(), contours.end());
    result_.changed.assign(contours.size(), false);
    result_.reports.resize(contours.size());
    for (const Contour& c : contours) result_.snaxels += c.curve.size();
  }

  WallMove run() {
    if (options_.reach == 0) return std::move(result_);
    walk();
    if (!find_off_wall()) return std::move(result_);
    const std::vector<Vertex> crossed = send_on();
    if (std::count(result_.changed.begin(), result_.changed.end(), true) > 0) evolve(crossed);
    return std::move(result_);
  }

 private:
  struct At {
    std::size_t contour, snaxel;
  };

  /// Every snaxel's walk across its curve, with heights over its background plane.
  void walk() {
    const double step = kStep * at_.edge;
    // No walk goes farther than across the whole mesh.
    const auto samples =
        std::size_t(std::floor(std::min(options_.reach * h_, at_.extent) / step)) + 1;
    std::vector<std::vector<SnaxelFrame>> frames;
    for (std::size_t k = 0; k < contours_.size(); ++k) {
      const Contour& c = contours_[k];
      frames.push_back(snaxel_frames(c.curve, at_.mesh, at_.normals, c.side));
      for (std::size_t i = 0; i < c.curve.size(); ++i) at_snaxel_.push_back({k, i});
    }
    std::vector<Vertex> centres;
    for (const At& a : at_snaxel_) centres.push_back(nearest_vertex(at_.mesh, snaxel(a).point));
    const detail::ContourBalls balls(at_.mesh, contours_, centres, h_);
    walks_.resize(at_snaxel_.size());
    detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 16)
    for (std::size_t j = 0; j < at_snaxel_.size(); ++j) {
      errors.run([&] {
        const SnaxelFrame& frame = frames[at_snaxel_[j].contour][at_snaxel_[j].snaxel];
        if (frame.inward.isZero()) return;
        const std::vector<Vertex> background = balls.background(j);
        if (background.empty()) return;
        const detail::Plane plane = detail::mean_normal_plane(at_.mesh, background, at_.normals);
        Walk walk{.points = walk_across(at_.mesh, at_.surface, snaxel(at_snaxel_[j]), frame.inward,
                                        step, samples)};
        for (const ClosestPoint& q : walk.points)
          walk.heights.push_back(plane.offset(q.position) / h_);
        walks_[j] = std::move(walk);
      });
    }
    errors.rethrow();
    double sum = 0;  // its sign is the relief's: an engraving's walks go down
    for (const std::optional<Walk>& walk : walks_) {
      if (walk)
        for (double z : walk->heights) sum += z;
    }
    sign_ = sum < 0 ? -1 : 1;
  }

  /// Per snaxel: whether it is off the wall, and where its walk reaches the level; the median
  /// of the latter over the snaxels on the wall. False if no snaxel is on the wall.
  bool find_off_wall() {
    off_.assign(at_snaxel_.size(), false);
    reaches_.assign(at_snaxel_.size(), std::nullopt);
    std::vector<double> on_wall;
    for (std::size_t j = 0; j < at_snaxel_.size(); ++j) {
      if (!walks_[j]) continue;
      double peak = -std::numeric_limits<double>::infinity();
      bool peaked = false;
      const std::vector<double>& heights = walks_[j]->heights;
      for (std::size_t s = 0; s < heights.size(); ++s) {
        const double z = sign_ * heights[s];
        if (!reaches_[j] && z >= options_.level) reaches_[j] = s;
        if (!peaked) {
          peaked = z < peak - kPeakDrop;
          peak = std::max(peak, z);
        }
      }
      off_[j] = peak < options_.level;
      if (!off_[j] && reaches_[j]) on_wall.push_back(double(*reaches_[j]));
    }
    result_.off_wall = std::size_t(std::count(off_.begin(), off_.end(), true));
    if (on_wall.empty()) return false;
    median_ = detail::quantile(on_wall, 0.5);
    return true;
  }

  /// How far, in walk steps, each snaxel is to be sent on.
  std::vector<double> moves() const {
    std::vector<double> moves(at_snaxel_.size(), 0.0);
    for (std::size_t j = 0; j < at_snaxel_.size(); ++j) {
      if (!reaches_[j]) continue;
      const double beyond = double(*reaches_[j]) - median_;
      if (off_[j]) moves[j] = std::max(0.0, beyond);
      // On the wall, but across flat surface for more than `halo` edge lengths beyond the
      // median: a flat stretch of the classifier's halo that the attraction did not cross.
      if (halo_ > 0 && !off_[j] && beyond > halo_ / kStep) {
        const std::vector<double>& heights = walks_[j]->heights;
        const auto until = std::ptrdiff_t(std::size_t(beyond)) + 1;
        if (std::all_of(heights.begin(), heights.begin() + until,
                        [&](double z) { return sign_ * z < kFlat; })) {
          moves[j] = beyond;
        }
      }
    }
    return moves;
  }

  /// The moves median-filtered along each curve; marks the contours with a snaxel sent on and
  /// returns the surface their walks cross to the wall.
  std::vector<Vertex> send_on() {
    const std::vector<double> move = moves();
    const int window = options_.window;
    std::vector<Vertex> crossed;
    sent_.assign(contours_.size(), 0);
    std::size_t first = 0;  // the index in at_snaxel_ of the current contour's first snaxel
    std::vector<double> near;
    for (std::size_t k = 0; k < contours_.size(); ++k) {
      const SnakeCurve& curve = contours_[k].curve;
      const auto n = std::ptrdiff_t(curve.size());
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::size_t j = first + std::size_t(i);
        if (move[j] == 0) continue;
        near.clear();
        for (std::ptrdiff_t d = -window; d <= window; ++d) {
          const std::ptrdiff_t other =
              curve.closed ? ((i + d) % n + n) % n : std::clamp<std::ptrdiff_t>(i + d, 0, n - 1);
          near.push_back(move[first + std::size_t(other)]);
        }
        std::nth_element(near.begin(), near.begin() + window, near.end());
        const auto steps = std::size_t(std::lround(std::min(near[std::size_t(window)], move[j])));
        if (steps == 0) continue;
        for (std::size_t s = 0; s <= steps; ++s) {
          crossed.push_back(nearest_vertex(at_.mesh, walks_[j]->points[s].point));
        }
        ++sent_[k];
        result_.changed[k] = true;
      }
      first += curve.size();
    }
    return crossed;
  }

  /// The contours with a snaxel sent on evolve into the open surface (at and beyond them, and
  /// what the walks cross, widened by an edge length) and stop at its edge, as the coarse phase
  /// does at the classification's; the evolution keeps them simple and apart. The field does
  /// not level off past the edge (-0.5 on the open surface, 0.5 plus the depth in edge lengths
  /// beyond it, up to kMaxDepth), so that a snaxel the internal terms pull over the edge is not
  /// carried on.
  void evolve(const std::vector<Vertex>& crossed) {
    const SurfaceMesh& mesh = at_.mesh;
    const double edge = at_.edge;
    const VertexData<double> side = signed_contour_distance(mesh, contours_);
    std::vector<bool> open(mesh.n_vertices());
    for (Vertex v : mesh.vertices()) open[v.idx()] = side[v] <= 0.5 * edge;
    BoundedDijkstra dijkstra(mesh);
    for (const Reached& r : dijkstra.run(crossed, edge)) open[r.vertex.idx()] = true;
    VertexData<double> field(mesh.n_vertices(), 0.5 + kMaxDepth);
    std::vector<Vertex> open_vertices;
    for (Vertex v : mesh.vertices()) {
      if (open[v.idx()]) field[v] = -0.5, open_vertices.push_back(v);
    }
    for (const Reached& r : dijkstra.run(open_vertices, kMaxDepth * edge)) {
      if (!open[r.vertex.idx()]) field[r.vertex] = 0.5 + r.distance / edge;
    }
    detail::PhaseEnergy energy(options_.weights, detail::PhaseEnergy::Deflation::Fixed,
                               options_.stop, mesh, field);
    const std::vector<EnergyTerm*> terms = energy.terms();
    // A snaxel moves at most an edge length an iteration (two candidates half an edge apart):
    // four times the iterations the walk's reach takes are enough for a move onto the wall.
    // An evolution still going then is running out over the surface: it stops unsettled, and
    // is put back below if it ran out by more than h.
    const int max_iterations = std::min(EvolutionOptions{}.max_iterations,
                                        int(std::ceil(4 * options_.reach * h_ / edge)) + 10);
    for (std::size_t k = 0; k < contours_.size(); ++k) {
      if (result_.changed[k]) {
        result_.contours[k].curve = resample(at_.surface, contours_[k].curve, edge);
      }
    }
    detail::evolve_apart(
        result_.contours, [&](std::size_t k, Contour& contour, std::span<const SnakeCurve> others) {
          if (!result_.changed[k]) return;
          result_.reports[k] =
              detail::evolve_contour(contour, at_, terms, edge, max_iterations, others);
          // The move goes into the relief's side: a contour that ran out by more than h anywhere
          // (where a sharp tip turns the inward direction round) is put back.
          for (const ClosestPoint& s : contour.curve.snaxels) {
            if (interpolate(mesh, side, s.point) < -h_) {
              contour = contours_[k];
              result_.changed[k] = false;
              return;
            }
          }
          result_.moved += sent_[k];
        });
  }

  const ClosestPoint& snaxel(const At& a) const {
    return contours_[a.contour].curve.snaxels[a.snaxel];
  }

  const SurfaceContext& at_;
  std::span<const Contour> contours_;
  double h_, halo_;
  const WallOptions& options_;
  WallMove result_;
  std::vector<At> at_snaxel_;  // every snaxel, contour by contour
  std::vector<std::optional<Walk>> walks_;
  double sign_ = 1;
  std::vector<bool> off_;
  std::vector<std::optional<std::size_t>> reaches_;
  double median_ = 0;
  std::vector<std::size_t> sent_;  // per contour, the snaxels sent on
};

}  // namespace

WallMove move_onto_walls(const SurfaceContext& at, std::span<const Contour> contours,
                         double relief_height, double halo, const WallOptions& options) {
  const double h = relief_height;
  if (!(h > 0)) throw InvalidInput(fmt::format("relief height {} is not positive", h));
  if (!(options.reach >= 0) || !(options.level > 0) || options.window < 0 || !(halo >= 0)) {
    throw InvalidInput(
        "the wall's reach, halo and window must not be negative, its level positive");
  }
  return WallMover(at, contours, h, halo, options).run();
}

}  // namespace reliefseg
