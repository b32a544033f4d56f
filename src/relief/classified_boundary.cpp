#include "reliefseg/relief/classified_boundary.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "relief_detail.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/relief/relief_height.h"
#include "reliefseg/snake/pinch_split.h"
#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

namespace {

/// The fewest relief-classified vertices a part of a split contour must enclose.
constexpr std::size_t kMinPartVertices = 20;

class ClassifiedTracer {
 public:
  ClassifiedTracer(const SurfaceContext& at, std::span<const int> labels,
                   const BoundaryOptions& options, const ClassifiedCoarseOptions& coarse)
      : at_(at),
        labels_(labels),
        radius_(options.texture_radius > 0 ? options.texture_radius
                                           : kDefaultRadiusEdges * at.edge),
        options_(options),
        coarse_(coarse),
        classification_(classification_energy(at.mesh, labels)) {}

  ClassifiedBoundary run(std::span<const Curve> curves) {
    auto start = detail::Clock::now();
    const double h = options_.relief_height;
    const double segment = coarse_.coarse_segment > 0 ? coarse_.coarse_segment
                           : h > 0                    ? 0.9 * h
                                                      : 0.5 * radius_;
    std::vector<Contour> contours = initial_contours(
        at_, curves, segment, [&](const SnakeCurve& snake) { return relief_side(snake); });
    for (std::size_t k = 0; k < contours.size(); ++k) {
      if (contours[k].side == SnakeSide::Outside) continue;
      if (std::optional<Failure> failure = on_background(contours[k].curve, k))
        return {{}, failure};
    }
    std::vector<EvolutionReport> reports(contours.size());
    detail::evolve_apart(contours,
                         [&](std::size_t k, Contour& contour, std::span<const SnakeCurve> others) {
                           // The halo fills narrow holes: a contour in one that lies mostly on
                           // relief labels has no edge of them to move to, and would run out over
                           // the relief; it is left to the optimisation.
                           if (contour.side == SnakeSide::Outside &&
                               2 * on_relief(contour.curve).length > curve_length(contour.curve)) {
                             reports[k] = {.converged = true};
                             return;
                           }
                           reports[k] = evolve(contour, segment, others);
                         });
    if (coarse_.pinch_gap > 0) split_pinched(contours, reports, segment);
    const double coarse_seconds = detail::seconds_since(start);
    start = detail::Clock::now();
    const bool estimated = !(h > 0);
    const double height = estimated ? estimate_height(contours) : h;
    ReliefBoundary b = finish_boundary(at_, std::move(contours), height, coarse_.spread, options_);
    b.coarse_reports = std::move(reports);
    b.height_estimated = estimated;
    b.coarse_seconds = coarse_seconds;
    b.optimisation_seconds = detail::seconds_since(start);
    return {std::move(b), std::nullopt};
  }

 private:
  EvolutionReport evolve(Contour& contour, double segment,
                         std::span<const SnakeCurve> others) const {
    detail::PhaseEnergy energy(coarse_.weights, detail::PhaseEnergy::Deflation::Fixed,
                               coarse_.classification, at_.mesh, classification_);
    return detail::evolve_contour(contour, at_, energy.terms(), segment, coarse_.max_iterations,
                                  others);
  }

  /// Splits the enclosing coarse contours that pinched themselves between two reliefs
  /// (snake/pinch_split.h; a part is kept when most of the vertices it encloses, at least
  /// kMinPartVertices, are classified relief), and evolves the parts on, apart from the
  /// others; each part's report counts its contour's iterations and seconds before the split.
  void split_pinched(std::vector<Contour>& contours, std::vector<EvolutionReport>& reports,
                     double segment) const {
    std::vector<Contour> split_contours;
    std::vector<EvolutionReport> split_reports;
    std::vector<bool> parts;
    auto background = [&](const Vec3& p) {
      return interpolate(at_.mesh, classification_, at_.surface.closest(p).point) < 0;
    };
    auto keep = [&](const SnakeCurve& part) {
      const std::vector<int> inside =
          contour_region(at_.mesh, std::array{Contour{part, SnakeSide::Enclosed}});
      std::size_t enclosed = 0, relief = 0;
      for (std::size_t i = 0; i < inside.size(); ++i) {
        enclosed += inside[i] != 0;
        relief += inside[i] != 0 && labels_[i] != 0;
      }
      return relief >= kMinPartVertices && 2 * relief >= enclosed;
    };
    for (std::size_t k = 0; k < contours.size(); ++k) {
      std::vector<SnakeCurve> split{contours[k].curve};
      if (contours[k].side == SnakeSide::Enclosed) {
        split = split_pinches(contours[k].curve, at_.mesh, at_.normals, coarse_.pinch_gap * segment,
                              background, keep);
      }
      for (SnakeCurve& part : split) {
        parts.push_back(split.size() > 1);
        split_contours.push_back({std::move(part), contours[k].side});
        split_reports.push_back(reports[k]);
      }
    }
    if (split_contours.size() == contours.size()) return;
    detail::evolve_apart(
        split_contours, [&](std::size_t k, Contour& contour, std::span<const SnakeCurve> others) {
          if (!parts[k]) return;
          contour.curve = resample(at_.surface, contour.curve, segment);
          detail::add_evolution(split_reports[k], evolve(contour, segment, others));
        });
    contours = std::move(split_contours);
    reports = std::move(split_reports);
  }

  /// How much of a snake lies on surface classified relief: in all, and its longest stretch
  /// with the point halfway along it (sampled every half mean edge length).
  struct OnRelief {
    double length = 0, longest = 0;
    Vec3 middle = Vec3::Zero();  ///< of the longest stretch
  };
  OnRelief on_relief(const SnakeCurve& snake) const {
    const double spacing = 0.5 * at_.edge;
    struct Sample {
      Vec3 position;
      double length;  ///< of the curve it stands for
      bool relief;
    };
    std::vector<Sample> samples;
    const std::size_t segments = snake.closed ? snake.size() : snake.size() - 1;
    for (std::size_t i = 0; i < segments; ++i) {
      const Vec3& a = snake.position(i);
      const Vec3 ab = snake.position(snake.next(i)) - a;
      const int count = std::max(1, int(std::ceil(ab.norm() / spacing)));
      for (int j = 0; j < count; ++j) {
        const ClosestPoint q =
            at_.surface.closest(a + (j + 0.5) / count * ab, snake.snaxels[i].point.face);
        samples.push_back(
            {q.position, ab.norm() / count, interpolate(at_.mesh, classification_, q.point) > 0});
      }
    }
    // Taken from a background sample on, so that a closed curve's stretch across its start
    // is one.
    const std::size_t n = samples.size();
    std::size_t first = 0;
    if (snake.closed) {
      while (first < n && samples[first].relief) ++first;
      if (first == n) first = 0;  // relief all round: one stretch
    }
    const auto at = [&](std::size_t k) -> const Sample& { return samples[(first + k) % n]; };
    OnRelief on;
    bool in_run = false;
    std::size_t begin = 0;
    double run = 0;
    for (std::size_t k = 0; k <= n; ++k) {
      if (k < n && at(k).relief) {
        if (!in_run) in_run = true, begin = k, run = 0;
        run += at(k).length;
        continue;
      }
      if (in_run && run > on.longest) {
        on.longest = run;
        double along = 0;
        std::size_t m = begin;
        while (along + at(m).length < 0.5 * run) along += at(m++).length;
        on.middle = at(m).position;
      }
      if (in_run) on.length += run;
      in_run = false;
    }
    return on;
  }

  /// Refuses a contour around the relief, or an open one, that runs over surface classified
  /// relief for more than the texture radius (ClassifiedBoundary::failure says why). Shorter
  /// stretches are specks and the halo's edge.
  std::optional<Failure> on_background(const SnakeCurve& snake, std::size_t k) const {
    const OnRelief on = on_relief(snake);
    if (on.longest <= radius_) return std::nullopt;
    return Failure{
        FailureReason::ContourOnRelief,
        fmt::format("contour {} runs over {:.3g} of surface classified as relief "
                    "(its middle at {:.4g} {:.4g} {:.4g}), more than the texture "
                    "radius {:.3g}: it crosses the relief, or the classifier takes "
                    "the background there for relief; draw it clear of the relief, "
                    "or add background spots where it runs",
                    k, on.longest, on.middle.x(), on.middle.y(), on.middle.z(), radius_)};
  }

  /// The side of an open snake with more relief, by the classification sampled across it at
  /// 1, 2, 4 and 8 texture radii.
  SnakeSide relief_side(const SnakeCurve& snake) const {
    const double r = radius_;
    const std::array distances{r, 2 * r, 4 * r, 8 * r};
    return detail::side_scoring_more(snake, at_.mesh, at_.surface, at_.normals, distances,
                                     [&](std::size_t, const SnaxelFrame&, const ClosestPoint& q) {
                                       return interpolate(at_.mesh, classification_, q.point);
                                     });
  }

  double estimate_height(std::span<const Contour> coarse) const {
    try {
      return std::abs(estimate_relief_step(at_, coarse, labels_, 2 * radius_).height);
    } catch (const InvalidInput&) {
      throw InvalidInput(
          "the relief height cannot be estimated: no coarse contour ends near both classes "
          "(give the relief height h)");
    }
  }

  const SurfaceContext& at_;
  std::span<const int> labels_;
  double radius_;
  const BoundaryOptions& options_;
  const ClassifiedCoarseOptions& coarse_;
  VertexData<double> classification_;
};

}  // namespace

ClassifiedBoundary trace_classified_boundary(const SurfaceContext& at, std::span<const int> labels,
                                             std::span<const Curve> contours,
                                             const BoundaryOptions& options,
                                             const ClassifiedCoarseOptions& coarse) {
  check_boundary_inputs(at, contours, options);
  if (!(coarse.coarse_segment >= 0)) {
    throw InvalidInput("the coarse segment length must not be negative");
  }
  return ClassifiedTracer(at, labels, options, coarse).run(contours);
}

}  // namespace reliefseg
