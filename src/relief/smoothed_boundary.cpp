#include "reliefseg/relief/smoothed_boundary.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "relief_detail.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/texture/local_properties.h"

namespace reliefseg {

namespace {

using Clock = std::chrono::steady_clock;
using detail::seconds_since;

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
  ClosestPointQuery surface{mesh};
  VertexData<Vec3> normals = vertex_normals(mesh);
  VertexData<double> planarity;  ///< 1-ring planarity over its 99th percentile of |P|
  VertexData<double> step;       ///< -sign(P) P^2

  explicit SmoothedSurface(SurfaceMesh smoothed) : mesh(std::move(smoothed)) {
    // Planarity is biased on and next to the mesh boundary (half rings, and a boundary smoothed
    // as a curve): 0 there, so that an open snake's ends follow the curve.
    planarity = VertexData<double>(mesh.n_vertices(), 0.0);
    for (Vertex v : mesh.vertices()) {
      const std::vector<Vertex> ring = mesh.one_ring(v);
      if (ring.empty() || mesh.is_boundary(v) ||
          std::any_of(ring.begin(), ring.end(), [&](Vertex w) { return mesh.is_boundary(w); }))
        continue;
      planarity[v] = reliefseg::planarity(mesh, normals, v, ring);
    }
    std::vector<double> magnitudes;
    for (double p : planarity.raw()) magnitudes.push_back(std::abs(p));
    const double p99 = magnitudes.empty() ? 0 : detail::quantile(magnitudes, 0.99);
    step = VertexData<double>(mesh.n_vertices(), 0.0);
    for (Vertex v : mesh.vertices()) {
      const double p = planarity[v] /= p99 > 0 ? p99 : 1.0;
      step[v] = -(p > 0 ? 1 : -1) * p * p;
    }
  }
};

class SmoothedTracer {
 public:
  SmoothedTracer(const SurfaceMesh& mesh, const SmoothedBoundaryOptions& options)
      : mesh_(mesh),
        options_(options),
        edge_(mean_edge_length(mesh)),
        radius_(options.texture_radius > 0 ? options.texture_radius : 8 * edge_),
        surface_(mesh),
        normals_(vertex_normals(mesh)) {}

  SmoothedBoundary run(const std::vector<Curve>& contours) {
    auto start = Clock::now();
    result_.smoothing_iterations = options_.smoothing_iterations > 0
                                       ? options_.smoothing_iterations
                                       : default_smoothing_iterations(radius_, edge_);
    const SmoothedSurface smoothed(smooth_mesh(
        mesh_, {.scheme = options_.scheme, .iterations = result_.smoothing_iterations}));
    result_.smoothing_seconds = seconds_since(start);
    const double segment = options_.coarse_segment > 0 ? options_.coarse_segment : 0.5 * radius_;
    std::vector<SnakeCurve> snakes;
    for (const Curve& contour : contours) {
      snakes.push_back(initial_snake(mesh_, surface_, contour, segment));
    }
    const std::vector<bool> holes = hole_contours(mesh_, snakes);
    ReliefBoundary& b = result_.boundary;
    for (std::size_t k = 0; k < snakes.size(); ++k) {
      SnakeCurve snake = resample(smoothed.surface, carried_to(smoothed.mesh, snakes[k]), segment);
      b.sides.push_back(!snake.closed ? rising_side(smoothed, snake)
                        : holes[k]    ? SnakeSide::Outside
                                      : SnakeSide::Enclosed);
      result_.on_smoothed.push_back(std::move(snake));
    }
    b.coarse_reports.resize(snakes.size());
    detail::evolve_apart(result_.on_smoothed, b.sides,
                         [&](std::size_t k, SnakeCurve& snake, std::span<const SnakeCurve> others) {
                           b.coarse_reports[k] =
                               evolve_on(smoothed, snake, b.sides[k], segment, others);
                         });
    for (const SnakeCurve& s : result_.on_smoothed) b.coarse.push_back(carried_to(mesh_, s));
    result_.step_support = step_support(smoothed);
    b.coarse_seconds = seconds_since(start);
    result_.smoothed = smoothed.mesh;
    start = Clock::now();
    result_.failure = optimise();
    b.optimisation_seconds = seconds_since(start);
    return std::move(result_);
  }

 private:
  /// The smooth-background snake's coarse and refinement phases for one contour.
  EvolutionReport evolve_on(const SmoothedSurface& smoothed, SnakeCurve& snake, SnakeSide side,
                            double segment, std::span<const SnakeCurve> others) {
    TensionEnergy tension(options_.tension);
    BendingEnergy bending(options_.bending);
    DeflationEnergy deflation(options_.deflation, {&tension, &bending});
    FieldEnergy feature(options_.step, smoothed.mesh, smoothed.step);
    const std::vector<EnergyTerm*> terms{&tension, &bending, &deflation, &feature};
    EvolutionReport report;
    for (int phase = 0; phase <= options_.refinements; ++phase) {
      if (phase > 0) {
        if (0.5 * segment < 2 * edge_) break;
        segment *= 0.5;
        snake = resample(smoothed.surface, snake, segment);
      }
      report = evolve_snake(snake, smoothed.mesh, smoothed.surface, smoothed.normals, terms,
                            {.segment_length = segment,
                             .side = side,
                             .max_iterations = options_.max_iterations,
                             .obstacles = others});
      if (!report.converged) ++unsettled_;
    }
    return report;
  }

  /// The side of an open snake towards which the smoothed surface rises, sampled across it at
  /// 1, 2 and 4 texture radii, heights along the snaxel's normal.
  SnakeSide rising_side(const SmoothedSurface& smoothed, const SnakeCurve& snake) const {
    const double r = radius_;
    return detail::side_scoring_more(
        snake, smoothed.mesh, smoothed.surface, smoothed.normals, {r, 2 * r, 4 * r},
        [&](std::size_t i, const SnaxelFrame& frame, const ClosestPoint& q) {
          return (q.position - snake.position(i)).dot(frame.normal);
        });
  }

  double step_support(const SmoothedSurface& smoothed) const {
    std::size_t on = 0, all = 0;
    for (const SnakeCurve& s : result_.on_smoothed) {
      for (const ClosestPoint& p : s.snaxels) {
        on += interpolate(smoothed.mesh, smoothed.planarity, p.point) >= kOnStep;
        ++all;
      }
    }
    return all ? double(on) / double(all) : 0.0;
  }

  /// h, the optimisation on the input mesh and the checks; returns the first failure, if any.
  std::string optimise() {
    ReliefBoundary& b = result_.boundary;
    std::vector<int> labels = contour_region(mesh_, b.coarse, b.sides);
    const auto inside = std::size_t(std::count(labels.begin(), labels.end(), 1));
    if (inside == 0) return "the snake collapsed: its contours enclose no vertex";
    if (inside == labels.size()) return "the snake's contours enclose the whole mesh";
    if (unsettled_ > 0) {
      return fmt::format(
          "the snake did not settle on the smoothed mesh: {} of its phases ran all {} "
          "iterations (no step holds it)",
          unsettled_, options_.max_iterations);
    }
    if (result_.step_support < options_.min_step_support) {
      return fmt::format(
          "no step survived the smoothing: {:.0f}% of the contour lies on a concave step, "
          "{:.0f}% needed ({} iterations of smoothing)",
          100 * result_.step_support, 100 * options_.min_step_support,
          result_.smoothing_iterations);
    }
    b.height_estimated = !(options_.relief_height > 0);
    if (b.height_estimated) {
      const std::optional<ReliefStep> step = step_across(b.coarse, labels);
      if (!step) return "the contours have no relief beside them";
      b.relief_height = step->height;
      if (!(b.relief_height > 0)) return not_raised(b.relief_height);
    } else {
      b.relief_height = options_.relief_height;
    }
    OptimisedContours optimised = optimise_contours(mesh_, surface_, normals_, b.coarse, b.sides,
                                                    b.relief_height, options_.optimisation);
    b.optimised = std::move(optimised.curves);
    b.final_reports = std::move(optimised.reports);
    b.wall = std::move(optimised.wall);
    b.foot = estimate_foot(mesh_, normals_, b.optimised, b.sides, b.relief_height, options_.foot);
    b.final = move_across(mesh_, surface_, normals_, b.optimised, b.sides, b.foot.shift,
                          mean_edge_length(mesh_));
    labels = contour_region(mesh_, b.final, b.sides);
    const std::optional<ReliefStep> step = step_across(b.final, labels);
    if (!step) return "the final contours have no relief beside them";
    result_.step = *step;
    if (!(step->height > 0)) return not_raised(step->height);
    if (step->height < options_.min_step_ratio * step->texture) {
      return fmt::format(
          "the step across the contour ({:.3g}) is not {:.3g} times higher than the texture "
          "beside it ({:.3g}): smoothing cannot tell them apart",
          step->height, options_.min_step_ratio, step->texture);
    }
    return {};
  }

  std::optional<ReliefStep> step_across(const std::vector<SnakeCurve>& snakes,
                                        const std::vector<int>& labels) const {
    try {
      return estimate_relief_step(snakes, mesh_, labels, normals_, 2 * radius_);
    } catch (const InvalidInput&) {  // no snaxel sees both sides
      return std::nullopt;
    }
  }

  static std::string not_raised(double height) {
    return fmt::format(
        "no raised step across the contour (the region it bounds lies {:.3g} below the "
        "background beside it): the smoothing approach found no relief",
        -height);
  }

  const SurfaceMesh& mesh_;
  const SmoothedBoundaryOptions& options_;
  double edge_, radius_;
  ClosestPointQuery surface_;
  VertexData<Vec3> normals_;
  SmoothedBoundary result_;
  int unsettled_ = 0;  // phases on the smoothed mesh that ran out of iterations
};

}  // namespace

SmoothedBoundary trace_smoothed_boundary(const SurfaceMesh& mesh,
                                         const std::vector<Curve>& contours,
                                         const SmoothedBoundaryOptions& options) {
  if (contours.empty()) throw InvalidInput("no initial contour");
  if (options.texture_radius < 0 || options.relief_height < 0 || options.coarse_segment < 0 ||
      options.smoothing_iterations < 0 || options.refinements < 0) {
    throw InvalidInput(
        "the texture radius, relief height, segment length, smoothing iterations and refinements "
        "must not be negative");
  }
  return SmoothedTracer(mesh, options).run(contours);
}

}  // namespace reliefseg
