#include "reliefseg/snake/snake_evolution.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "detail/parallel.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

/// A snaxel's frame and candidates are found again at its visit when its neighbours' moves
/// have turned its inward direction by more than about 1.8 degrees (cosine 0.9995): finding
/// them again after every such move took 30% longer on the seven scenes and changed the
/// contours as little (docs/snakes.md).
constexpr double kRefreshCosine = 0.9995;

Vec3 interpolated_normal(const SurfaceMesh& mesh, const VertexData<Vec3>& normals,
                         const SurfacePoint& p) {
  return interpolate(mesh, normals, p).normalized();
}

/// Distance between segments pq and rs (Ericson, Real-Time Collision Detection, §5.1.9).
double segment_distance(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  const Vec3 d1 = q - p, d2 = s - r, w = p - r;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(w);
  double t1 = 0, t2 = 0;
  if (a <= 1e-300 && e <= 1e-300) return w.norm();
  if (a <= 1e-300) {
    t2 = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(w);
    if (e <= 1e-300) {
      t1 = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      t1 = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t2 = (b * t1 + f) / e;
      if (t2 < 0) {
        t2 = 0, t1 = std::clamp(-c / a, 0.0, 1.0);
      } else if (t2 > 1) {
        t2 = 1, t1 = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p + t1 * d1) - (r + t2 * d2)).norm();
}

/// +1 if n x t points to the side the snake moves into, -1 otherwise.
double side_sign(const SnakeCurve& curve, const SurfaceMesh& mesh, const VertexData<Vec3>& normals,
                 SnakeSide side) {
  if (side == SnakeSide::Left) return 1;
  if (side == SnakeSide::Right) return -1;
  // Enclosed: the sign of the curve's area about its mean normal (positive when it turns
  // counter-clockwise, seen from outside, so that its left is inside); Outside the opposite.
  Vec3 mean_normal = Vec3::Zero(), centre = Vec3::Zero();
  for (const ClosestPoint& s : curve.snaxels) {
    mean_normal += interpolated_normal(mesh, normals, s.point);
    centre += s.position;
  }
  centre /= double(curve.size());
  Vec3 area = Vec3::Zero();
  for (std::size_t i = 0; i < curve.size(); ++i) {
    area += (curve.position(i) - centre).cross(curve.position(curve.next(i)) - centre);
  }
  const double enclosed = area.dot(mean_normal) >= 0 ? 1 : -1;
  return side == SnakeSide::Enclosed ? enclosed : -enclosed;
}

SnaxelFrame frame_at(const SnakeCurve& curve, std::size_t i, const SurfaceMesh& mesh,
                     const VertexData<Vec3>& normals, double sign) {
  SnaxelFrame frame;
  frame.normal = interpolated_normal(mesh, normals, curve.snaxels[i].point);
  const Vec3 tangent = curve.position(curve.next(i)) - curve.position(curve.previous(i));
  const Vec3 inward = sign * frame.normal.cross(tangent);
  if (inward.squaredNorm() > 0) frame.inward = inward.normalized();
  return frame;
}

/// The segments of some curves in a uniform grid of cubes, each in every cell that its box,
/// widened by a slack, overlaps: a segment whose ends stay within the slack of where they were
/// when it was added lies in the cells round any box it comes near. Cells are hashed (a
/// collision only puts more segments in a cell).
class SegmentGrid {
 public:
  struct Segment {
    const SnakeCurve* curve;
    std::size_t index;  ///< from snaxel index to index + 1
  };

  explicit SegmentGrid(double cell) : cell_(cell) {}

  void add(const SnakeCurve& curve, std::size_t j, double slack) {
    const Vec3& q = curve.position(j);
    const Vec3& r = curve.position((j + 1) % curve.size());
    const Vec3 widen = Vec3::Constant(slack);
    for_cells(q.cwiseMin(r) - widen, q.cwiseMax(r) + widen, [&](std::uint64_t key) {
      cells_[key].push_back({&curve, j});
    });
  }

  /// Whether f holds for every segment in the cells the box [lo, hi] overlaps (some more than
  /// once).
  template <typename F>
  bool all_near(const Vec3& lo, const Vec3& hi, F&& f) const {
    bool all = true;
    for_cells(lo, hi, [&](std::uint64_t key) {
      if (!all) return;
      const auto cell = cells_.find(key);
      if (cell == cells_.end()) return;
      for (const Segment& s : cell->second) {
        if (!f(s)) {
          all = false;
          return;
        }
      }
    });
    return all;
  }

 private:
  template <typename F>
  void for_cells(const Vec3& lo, const Vec3& hi, F&& f) const {
    // Cell indices clamped to 2^40 either way, so that coordinates far from the origin (up to
    // the readers' 1e150) do not overflow; cells beyond share an index, which only merges them.
    const auto index = [&](double x) {
      return std::int64_t(std::clamp(std::floor(x / cell_), -0x1p40, 0x1p40));
    };
    const auto hash = [](std::int64_t i, std::uint64_t k) { return std::uint64_t(i) * k; };
    for (std::int64_t x = index(lo.x()); x <= index(hi.x()); ++x) {
      for (std::int64_t y = index(lo.y()); y <= index(hi.y()); ++y) {
        for (std::int64_t z = index(lo.z()); z <= index(hi.z()); ++z) {
          f(hash(x, 0x9E3779B97F4A7C15ULL) ^ hash(y, 0xC2B2AE3D27D4EB4FULL) ^
            hash(z, 0x165667B19E3779F9ULL));
        }
      }
    }
  }

  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Segment>> cells_;
};

class GreedyEvolution {
 public:
  GreedyEvolution(SnakeCurve& curve, const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                  const VertexData<Vec3>& normals, std::span<EnergyTerm* const> terms,
                  const EvolutionOptions& options)
      : curve_(curve),
        mesh_(mesh),
        surface_(surface),
        normals_(normals),
        terms_(terms),
        options_(options),
        step_(options.step > 0 ? options.step : 0.5 * options.segment_length),
        border_(mesh) {}

  EvolutionReport run() {
    EvolutionReport report;
    int stalled = 0;
    std::array<double, kStallIterations> advances{};  // the last iterations', in turn
    while (report.iterations < options_.max_iterations) {
      ++report.iterations;
      advance_ = 0;
      report.moves = iterate();
      const std::size_t snaxels = curve_.size();
      curve_ = resample(surface_, curve_, options_.segment_length);
      // Converged when (almost) nothing moves, or when the moves have cancelled out (a few
      // snaxels stepping back and forth) in each of kStallIterations iterations in a row, or
      // over them (snaxels moving out in one iteration and back in the next).
      const double small = 0.02 * step_ * double(snaxels);
      stalled = std::abs(advance_) < small ? stalled + 1 : 0;
      advances[std::size_t(report.iterations % kStallIterations)] = advance_;
      double net = 0;
      for (double a : advances) net += a;
      const bool cancelled = report.iterations >= kStallIterations && std::abs(net) < small;
      if (double(report.moves) <= options_.converged_moves * double(snaxels) ||
          stalled >= kStallIterations || cancelled) {
        report.converged = true;
        break;
      }
    }
    if (!curve_.closed) trim_border_runs();
    return report;
  }

 private:
  /// Cuts off each end's run of snaxels along the border (three or more within 1.5 segments
  /// of it): the border bounds the region there itself, and an end whose neighbours have come
  /// to lie along the border can no longer slide. The new end is the border point nearest the
  /// run's last snaxel.
  void trim_border_runs() {
    if (border_.empty()) return;
    auto& s = curve_.snaxels;
    auto near = [&](std::size_t i) {
      return (border_.nearest(s[i].position) - s[i].position).norm() <=
             1.5 * options_.segment_length;
    };
    for (const bool back : {false, true}) {
      std::size_t k = 0;  // the run's length, leaving at least two snaxels after it
      while (k + 2 < s.size() && near(back ? s.size() - 1 - k : k)) ++k;
      if (k < 3) continue;
      const std::size_t last = back ? s.size() - k : k - 1;  // the run's last snaxel
      const ClosestPoint end = surface_.closest(border_.nearest(s[last].position));
      if (back) {
        s.erase(s.begin() + std::ptrdiff_t(last), s.end());
        s.push_back(end);
      } else {
        s.erase(s.begin(), s.begin() + std::ptrdiff_t(last) + 1);
        s.insert(s.begin(), end);
      }
    }
  }

  /// One pass over the snaxels, in order; returns how many moved. Each snaxel's frame depends
  /// on its neighbours, so the frames and candidates of all snaxels are first found in
  /// parallel from the curve as it stands (the closest-point queries are most of the time);
  /// a snaxel whose neighbours' moves since have turned its frame (kRefreshCosine) gets its
  /// own found again when it is visited.
  std::size_t iterate() {
    const double sign = side_sign(curve_, mesh_, normals_, options_.side);
    const std::size_t n = curve_.size();
    frames_.resize(n);
    sliding_.assign(n, 0);
    candidates_.resize(n * width());
    detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 16)
    for (std::ptrdiff_t s = 0; s < std::ptrdiff_t(n); ++s) {
      errors.run([&] {
        const std::size_t i = std::size_t(s);
        frames_[i] = frame_at(curve_, i, mesh_, normals_, sign);
        // An open snake's end on the mesh boundary slides along it.
        sliding_[i] = !curve_.closed && (i == 0 || i + 1 == n) &&
                      border_.contains(curve_.position(i), 1e-3 * options_.segment_length);
        if (frames_[i].inward.squaredNorm() > 0) place_candidates(i);
      });
    }
    errors.rethrow();
    for (EnergyTerm* term : terms_) term->begin_pass(curve_, frames_);
    build_grid(2 * options_.candidates * step_);
    std::size_t moves = 0;
    std::vector<double> total;
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < n; ++i) {
      const SnaxelFrame now = frame_at(curve_, i, mesh_, normals_, sign);
      if (now.inward.squaredNorm() == 0) continue;
      if (now.inward.dot(frames_[i].inward) < kRefreshCosine) {
        frames_[i] = now;
        place_candidates(i);
      }
      const SnaxelFrame& frame = frames_[i];
      const std::span<const ClosestPoint> candidates(candidates_.data() + i * width(), width());
      const SnaxelContext context{curve_,    i, frame.normal, frame.inward, options_.segment_length,
                                  candidates};
      total.assign(width(), 0.0);
      for (EnergyTerm* term : terms_) {
        term->begin_snaxel(context);
        for (std::size_t c = 0; c < width(); ++c) {
          total[c] += term->weight() * term->energy(context, candidates[c]);
        }
      }
      // The candidate of lowest total (the first of equals) that keeps the curve simple, or
      // stay unless one is strictly better. Tried from the lowest total, so that keeps_simple,
      // linear in the curves' length, runs about once a snaxel, not once a better candidate.
      const std::size_t stay = std::size_t(options_.candidates);
      order.resize(width());
      std::iota(order.begin(), order.end(), std::size_t(0));
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return total[a] < total[b] || (std::isnan(total[b]) && !std::isnan(total[a]));
      });
      std::size_t best = stay;
      for (std::size_t c : order) {
        if (!(total[c] < total[stay])) break;
        if (keeps_simple(i, candidates[c].position) &&
            (!sliding_[i] || follows(i, candidates[c].position))) {
          best = c;
          break;
        }
      }
      if (best != stay) {
        const Vec3 move = candidates[best].position - curve_.position(i);
        advance_ += move.dot(frame.inward);
        curve_.snaxels[i] = candidates[best];
        ++moves;
        // A move beyond the grid's slack (a candidate projected far onto the surface): the
        // grid is built again around the curve as it is now.
        if (move.norm() > slack_) build_grid(2 * move.norm());
      }
    }
    return moves;
  }

  std::size_t width() const {
    return std::size_t(2 * options_.candidates + 1);
  }

  /// Snaxel i's candidates along its frame: candidate c is c - candidates steps inwards.
  void place_candidates(std::size_t i) {
    const int k_max = options_.candidates;
    const ClosestPoint& here = curve_.snaxels[i];
    for (int c = 0; c <= 2 * k_max; ++c) {
      const Vec3 target = here.position + (c - k_max) * step_ * frames_[i].inward;
      candidates_[i * width() + std::size_t(c)] =
          c == k_max
              ? here
              : surface_.closest(sliding_[i] ? border_.nearest(target) : target, here.point.face);
    }
  }

  /// Whether an end sliding to p stays behind its neighbour along the slide: ends follow the
  /// curve and do not lead it (the mesh boundary, where features are cut short, must not
  /// drag an open snake past the relief).
  bool follows(std::size_t i, const Vec3& p) const {
    const Vec3 slide = p - curve_.position(i);
    if (slide.squaredNorm() == 0) return true;
    const std::size_t neighbour = i == 0 ? 1 : i - 1;
    return (p - curve_.position(neighbour)).dot(slide.normalized()) <= step_;
  }

  /// The segments of the curve and of the obstacles in a grid of cells a few segments wide,
  /// the curve's with `slack`: as far as a snaxel may move in this pass.
  void build_grid(double slack) {
    slack_ = slack;
    grid_ = SegmentGrid(2 * slack + 2 * options_.segment_length);
    for (std::size_t j = 0; j < segments(curve_); ++j) grid_.add(curve_, j, slack);
    for (const SnakeCurve& other : options_.obstacles) {
      for (std::size_t j = 0; j < segments(other); ++j) grid_.add(other, j, 0);
    }
  }

  static std::size_t segments(const SnakeCurve& c) {
    return c.size() < 2 ? 0 : c.closed ? c.size() : c.size() - 1;
  }

  /// Whether moving snaxel i to p keeps its two new segments a quarter segment away from
  /// every segment of the curve that does not share a snaxel with them, and from every
  /// segment of the obstacles (those in the grid's cells round them).
  bool keeps_simple(std::size_t i, const Vec3& p) const {
    const std::size_t prev = curve_.previous(i), next = curve_.next(i);
    const Vec3& a = curve_.position(prev);
    const Vec3& b = curve_.position(next);
    const double clearance = 0.25 * options_.segment_length;
    const Vec3 widen = Vec3::Constant(clearance);
    return grid_.all_near(a.cwiseMin(b).cwiseMin(p) - widen, a.cwiseMax(b).cwiseMax(p) + widen,
                          [&](const SegmentGrid::Segment& s) {
                            const std::size_t j = s.index, k = (j + 1) % s.curve->size();
                            // Segments (prev, i) and (i, next) and those touching prev or next are
                            // adjacent.
                            if (s.curve == &curve_ && (j == prev || j == i || k == i || k == prev ||
                                                       j == next || k == next)) {
                              return true;
                            }
                            const Vec3& q = s.curve->position(j);
                            const Vec3& r = s.curve->position(k);
                            return segment_distance(a, p, q, r) >= clearance &&
                                   segment_distance(p, b, q, r) >= clearance;
                          });
  }

  SnakeCurve& curve_;
  const SurfaceMesh& mesh_;
  const ClosestPointQuery& surface_;
  const VertexData<Vec3>& normals_;
  std::span<EnergyTerm* const> terms_;
  const EvolutionOptions& options_;
  double step_;
  MeshBorder border_;
  double advance_ = 0;  // sum of the moves' inward components in this iteration
  // This pass's frames, sliding ends and candidates (width() per snaxel).
  std::vector<SnaxelFrame> frames_;
  std::vector<char> sliding_;
  std::vector<ClosestPoint> candidates_;
  SegmentGrid grid_{1};  // this pass's segments (build_grid)
  double slack_ = 0;
  static constexpr int kStallIterations = 10;
};

void check_side(const SnakeCurve& curve, SnakeSide side) {
  if (!curve.closed && (side == SnakeSide::Enclosed || side == SnakeSide::Outside)) {
    throw InvalidInput("an open snake encloses nothing: give the side it moves into");
  }
}

}  // namespace

std::vector<SnaxelFrame> snaxel_frames(const SnakeCurve& curve, const SurfaceMesh& mesh,
                                       const VertexData<Vec3>& vertex_normals, SnakeSide side) {
  check_side(curve, side);
  const double sign = side_sign(curve, mesh, vertex_normals, side);
  std::vector<SnaxelFrame> frames;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    frames.push_back(frame_at(curve, i, mesh, vertex_normals, sign));
  }
  return frames;
}

EvolutionReport evolve_snake(SnakeCurve& curve, const SurfaceMesh& mesh,
                             const ClosestPointQuery& surface,
                             const VertexData<Vec3>& vertex_normals,
                             std::span<EnergyTerm* const> terms, const EvolutionOptions& options) {
  if (!(options.segment_length > 0)) {
    throw InvalidInput(
        fmt::format("snake segment length {} is not positive", options.segment_length));
  }
  if (options.candidates < 1) throw InvalidInput("a snake needs at least one candidate per side");
  if (curve.size() < (curve.closed ? 3u : 2u)) {
    throw InvalidInput(fmt::format("a {} snake needs at least {} snaxels, this one has {}",
                                   curve.closed ? "closed" : "open", curve.closed ? 3 : 2,
                                   curve.size()));
  }
  check_side(curve, options.side);
  const auto start = std::chrono::steady_clock::now();
  EvolutionReport report =
      GreedyEvolution(curve, mesh, surface, vertex_normals, terms, options).run();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace reliefseg
