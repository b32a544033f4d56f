#include "reliefseg/relief/smoothed_boundary.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "relief_detail.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/texture/local_properties.h"
#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

namespace {

/// A snaxel on a quarter of the planarity's 99th percentile or more lies on a concave step.
constexpr double kOnStep = 0.25;

/// The snake with every snaxel at the same face and barycentric coordinates on `mesh`.
SnakeCurve carried_to(const SurfaceMesh& mesh, SnakeCurve snake) {
  for (ClosestPoint& s : snake.snaxels) s.position = position(mesh, s.point), s.distance = 0;
  return snake;
}

/// The smoothed mesh with what its snake needs: closest points, normals, the step field.
struct SmoothedSurface {
  SurfaceMesh mesh;
  SurfaceContext at{mesh};
  VertexData<double> planarity;  ///< 1-ring planarity over its component's 99th percentile of |P|
  VertexData<double> step;       ///< -sign(P) P^2

  explicit SmoothedSurface(SurfaceMesh smoothed)
      : mesh(std::move(smoothed)), planarity(mesh.n_vertices(), 0.0), step(mesh.n_vertices(), 0.0) {
    // Planarity is biased on and next to the mesh boundary (half rings, and a boundary smoothed
    // as a curve): 0 there, so that an open snake's ends follow the curve.
    for (Vertex v : mesh.vertices()) {
      const std::vector<Vertex> ring = mesh.one_ring(v);
      if (ring.empty() || mesh.is_boundary(v) ||
          std::any_of(ring.begin(), ring.end(), [&](Vertex w) { return mesh.is_boundary(w); }))
        continue;
      planarity[v] = reliefseg::planarity(mesh, at.normals, v, ring);
    }
    // Each connected component over its own percentile: a distant part of the scan does not
    // rescale the field under the contours.
    const Components parts = connected_components(mesh);
    std::vector<std::vector<double>> values(parts.count);
    for (Vertex v : mesh.vertices()) values[parts.vertex_component[v]].push_back(planarity[v]);
    for (std::vector<double>& part : values) detail::normalise_by_p99(part);
    std::vector<std::size_t> taken(parts.count, 0);
    for (Vertex v : mesh.vertices()) {
      const Index c = parts.vertex_component[v];
      planarity[v] = values[c][taken[c]++];
      step[v] = detail::step_energy(planarity[v]);
    }
  }
};

Failure failed(FailureReason reason, std::string message) {
  return {reason, std::move(message)};
}

Failure not_raised(double height) {
  return failed(FailureReason::NotRaised,
                fmt::format("no raised step across the contour (the region it bounds lies {:.3g} "
                            "below the background beside it): the smoothing approach found no "
                            "relief",
                            -height));
}

/// The median distance from the snaxels of an open snake to the nearest other open curve (its
/// polyline), the curve the snake follows being the nearest; 0 with no other open curve.
double gap_to_other_open(const SnakeCurve& snake, std::span<const Curve> curves) {
  std::vector<double> medians;
  for (const Curve& c : curves) {
    if (c.closed || c.points.size() < 2) continue;
    std::vector<double> distance;
    for (const ClosestPoint& s : snake.snaxels) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k + 1 < c.points.size(); ++k) {
        const Vec3 q = nearest_on_segment(s.position, c.points[k], c.points[k + 1]);
        nearest = std::min(nearest, (s.position - q).norm());
      }
      distance.push_back(nearest);
    }
    std::nth_element(distance.begin(), distance.begin() + distance.size() / 2, distance.end());
    medians.push_back(distance[distance.size() / 2]);
  }
  if (medians.size() < 2) return 0;
  std::sort(medians.begin(), medians.end());
  return medians[1];
}

class SmoothedTracer {
 public:
  SmoothedTracer(const SurfaceContext& at, const BoundaryOptions& options,
                 const SmoothedCoarseOptions& coarse)
      : at_(at),
        options_(options),
        coarse_(coarse),
        radius_(coarse.texture_radius > 0    ? coarse.texture_radius
                : options.texture_radius > 0 ? options.texture_radius
                                             : kDefaultRadiusEdges * at.edge) {
    options_.texture_radius = radius_;
  }

  SmoothedBoundary run(std::span<const Curve> curves) {
    auto start = detail::Clock::now();
    result_.radius = radius_;
    result_.smoothing_iterations = coarse_.smoothing_iterations > 0
                                       ? coarse_.smoothing_iterations
                                       : default_smoothing_iterations(radius_, at_.edge);
    const SmoothedSurface smoothed(smooth_mesh(
        at_.mesh, {.scheme = coarse_.scheme, .iterations = result_.smoothing_iterations}));
    result_.smoothing_seconds = detail::seconds_since(start);
    const double segment = coarse_.coarse_segment > 0 ? coarse_.coarse_segment : 0.5 * radius_;
    auto on_smoothed = [&](const SnakeCurve& snake) {
      return resample(smoothed.at.surface, carried_to(smoothed.mesh, snake), segment);
    };
    for (Contour& c : initial_contours(at_, curves, segment, [&](const SnakeCurve& snake) {
           return rising_side(smoothed, on_smoothed(snake), curves);
         })) {
      result_.on_smoothed.push_back({on_smoothed(c.curve), c.side});
    }
    std::vector<EvolutionReport> reports(result_.on_smoothed.size());
    detail::evolve_apart(result_.on_smoothed,
                         [&](std::size_t k, Contour& contour, std::span<const SnakeCurve> others) {
                           reports[k] = evolve_on(smoothed, contour, segment, others);
                         });
    std::vector<Contour> coarse;
    for (const Contour& c : result_.on_smoothed) {
      coarse.push_back({carried_to(at_.mesh, c.curve), c.side});
    }
    result_.step_support = step_support(smoothed);
    const double coarse_seconds = detail::seconds_since(start);
    result_.smoothed = smoothed.mesh;
    start = detail::Clock::now();
    result_.failure = optimise(std::move(coarse));
    ReliefBoundary& b = result_.boundary;
    b.coarse_reports = std::move(reports);
    b.coarse_seconds = coarse_seconds;
    b.optimisation_seconds = detail::seconds_since(start);
    return std::move(result_);
  }

 private:
  /// The smooth-background snake's coarse and refinement phases for one contour.
  EvolutionReport evolve_on(const SmoothedSurface& smoothed, Contour& contour, double segment,
                            std::span<const SnakeCurve> others) {
    detail::PhaseEnergy energy(coarse_.weights, detail::PhaseEnergy::Deflation::Balanced,
                               coarse_.step, smoothed.mesh, smoothed.step);
    const std::vector<EnergyTerm*> terms = energy.terms();
    EvolutionReport report;
    for (int phase = 0; phase <= coarse_.refinements; ++phase) {
      if (phase > 0) {
        if (0.5 * segment < 2 * at_.edge) break;
        segment *= 0.5;
        contour.curve = resample(smoothed.at.surface, contour.curve, segment);
      }
      report = detail::evolve_contour(contour, smoothed.at, terms, segment, coarse_.max_iterations,
                                      others);
      if (!report.converged) ++unsettled_;
    }
    return report;
  }

  /// The side of an open snake towards which the smoothed surface rises, heights along the
  /// snaxel's normal sampled across it at r, 2 r, 4 r, and on at twice the distance up to half
  /// the gap to the nearest other open contour (a band's far side): the relief lies within
  /// that gap, drawn 1-8 h from each contour, and r, 8 mean edges, shrinks with the mesh's
  /// resolution (at 230k vertices of held-out random scene 10018, 4 r was 6.8 mm, the relief
  /// 7.1 mm away, and the rise nearer the contour pointed to the other side).
  SnakeSide rising_side(const SmoothedSurface& smoothed, const SnakeCurve& snake,
                        std::span<const Curve> curves) const {
    const double r = radius_, reach = std::max(4 * r, 0.5 * gap_to_other_open(snake, curves));
    std::vector<double> distances;
    for (double d = r; d <= reach * (1 + 1e-9); d *= 2) distances.push_back(d);
    return detail::side_scoring_more(
        snake, smoothed.mesh, smoothed.at.surface, smoothed.at.normals, distances,
        [&](std::size_t i, const SnaxelFrame& frame, const ClosestPoint& q) {
          return (q.position - snake.position(i)).dot(frame.normal);
        });
  }

  double step_support(const SmoothedSurface& smoothed) const {
    std::size_t on = 0, all = 0;
    for (const Contour& c : result_.on_smoothed) {
      for (const ClosestPoint& p : c.curve.snaxels) {
        on += interpolate(smoothed.mesh, smoothed.planarity, p.point) >= kOnStep;
        ++all;
      }
    }
    return all ? double(on) / double(all) : 0.0;
  }

  /// The checks on the coarse contours, h, finish_boundary on the input mesh and the checks on
  /// its result; returns the first failure, if any.
  std::optional<Failure> optimise(std::vector<Contour> coarse) {
    ReliefBoundary& b = result_.boundary;
    b.coarse = std::move(coarse);
    std::vector<int> labels = contour_region(at_.mesh, b.coarse);
    const auto inside = std::size_t(std::count(labels.begin(), labels.end(), 1));
    if (inside == 0) {
      return failed(FailureReason::Collapsed,
                    "the snake collapsed: its contours enclose no vertex");
    }
    if (inside == labels.size()) {
      return failed(FailureReason::WholeMesh, "the snake's contours enclose the whole mesh");
    }
    if (unsettled_ > 0) {
      return failed(FailureReason::Unsettled,
                    fmt::format("the snake did not settle on the smoothed mesh: {} of its phases "
                                "ran all {} iterations (no step holds it)",
                                unsettled_, coarse_.max_iterations));
    }
    if (result_.step_support < coarse_.min_step_support) {
      return failed(FailureReason::NoStep,
                    fmt::format("no step survived the smoothing: {:.0f}% of the contour lies on "
                                "a concave step, {:.0f}% needed ({} iterations of smoothing)",
                                100 * result_.step_support, 100 * coarse_.min_step_support,
                                result_.smoothing_iterations));
    }
    b.height_estimated = !(options_.relief_height > 0);
    b.relief_height = options_.relief_height;
    if (b.height_estimated) {
      const std::optional<ReliefStep> step = step_across(b.coarse, labels);
      if (!step) {
        return failed(FailureReason::NoReliefBeside, "the contours have no relief beside them");
      }
      b.relief_height = step->height;
      if (!(b.relief_height > 0)) return not_raised(b.relief_height);
    }
    const bool estimated = b.height_estimated;
    b = finish_boundary(at_, std::move(b.coarse), b.relief_height, coarse_.spread, options_);
    b.height_estimated = estimated;
    labels = contour_region(at_.mesh, b.final);
    const std::optional<ReliefStep> step = step_across(b.final, labels);
    if (!step) {
      return failed(FailureReason::NoReliefBeside, "the final contours have no relief beside them");
    }
    result_.step = *step;
    if (!(step->height > 0)) return not_raised(step->height);
    if (step->height < coarse_.min_step_ratio * step->texture) {
      return failed(FailureReason::StepBelowTexture,
                    fmt::format("the step across the contour ({:.3g}) is not {:.3g} times higher "
                                "than the texture beside it ({:.3g}): smoothing cannot tell them "
                                "apart",
                                step->height, coarse_.min_step_ratio, step->texture));
    }
    return check_step_along(*step, options_.max_stepless);
  }

  std::optional<ReliefStep> step_across(std::span<const Contour> contours,
                                        const std::vector<int>& labels) const {
    try {
      return estimate_relief_step(at_, contours, labels, 2 * radius_);
    } catch (const InvalidInput&) {  // no snaxel sees both sides
      return std::nullopt;
    }
  }

  const SurfaceContext& at_;
  BoundaryOptions options_;  // with this approach's r
  const SmoothedCoarseOptions& coarse_;
  double radius_;
  SmoothedBoundary result_;
  int unsettled_ = 0;  // phases on the smoothed mesh that ran out of iterations
};

}  // namespace

SmoothedBoundary trace_smoothed_boundary(const SurfaceContext& at, std::span<const Curve> contours,
                                         const BoundaryOptions& options,
                                         const SmoothedCoarseOptions& coarse) {
  check_boundary_inputs(at, contours, options);
  if (!(coarse.coarse_segment >= 0) || coarse.smoothing_iterations < 0 || coarse.refinements < 0 ||
      !(coarse.texture_radius >= 0) || !std::isfinite(coarse.texture_radius)) {
    throw InvalidInput(
        "the segment length, smoothing iterations, refinements and the smoothing's texture "
        "radius must be finite and not negative");
  }
  // The umbrella step spreads a vertex over about edge * sqrt(iterations / 2): beyond
  // 2 (extent / edge)^2 iterations the whole mesh is one blur.
  const double most = 2 * (at.extent / at.edge) * (at.extent / at.edge);
  if (double(coarse.smoothing_iterations) > most) {
    throw InvalidInput(fmt::format(
        "{} smoothing iterations: more than the {:.0f} after which the whole mesh is smoothed "
        "into one blur",
        coarse.smoothing_iterations, most));
  }
  if (coarse.retries < 0 || !(coarse.retry_growth > 1) || !std::isfinite(coarse.retry_growth)) {
    throw InvalidInput(fmt::format(
        "the smoothing's retries ({}) must not be negative and their growth ({}) must exceed 1",
        coarse.retries, coarse.retry_growth));
  }
  SmoothedBoundary first = SmoothedTracer(at, options, coarse).run(contours);
  const bool scale_given = options.texture_radius > 0 || coarse.smoothing_iterations > 0;
  if (!first.failure || scale_given) return first;
  SmoothedCoarseOptions larger = coarse;
  for (int k = 1; k <= coarse.retries; ++k) {
    larger.texture_radius = first.radius * std::pow(coarse.retry_growth, k);
    SmoothedBoundary next;
    try {
      next = SmoothedTracer(at, options, larger).run(contours);
    } catch (const InvalidInput&) {  // a contour too short for the larger segments
      break;
    }
    if (!next.failure) {
      next.retries = {{first.radius, first.smoothing_iterations, *first.failure}};
      next.retries.insert(next.retries.end(), first.retries.begin(), first.retries.end());
      return next;
    }
    first.retries.push_back({next.radius, next.smoothing_iterations, *next.failure});
  }
  if (first.retries.empty()) return first;
  std::string radii;
  for (const SmoothingAttempt& a : first.retries) {
    radii += fmt::format("{}{:.3g}", radii.empty() ? "" : ", ", a.radius);
  }
  first.failure->message += fmt::format(
      " (at r = {:.3g}; runs with more smoothing, r = {}, failed as well)", first.radius, radii);
  return first;
}

}  // namespace reliefseg
