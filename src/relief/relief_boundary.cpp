#include "reliefseg/relief/relief_boundary.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "relief_detail.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/relief/relief_height.h"
#include "reliefseg/relief/relief_wall.h"
#include "reliefseg/snake/pinch_split.h"
#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

namespace {

using Clock = std::chrono::steady_clock;
using detail::seconds_since;

/// The fewest relief-classified vertices a part of a split contour must enclose.
constexpr std::size_t kMinPartVertices = 20;

/// The smallest radius of the contour optimisation's planarity balls, in mean edge lengths.
constexpr double kMinBallEdges = 2;

/// The normalised integral planarity P over balls of radius `ball`, and E_f^o = -sign(P) P^2,
/// within `reach` of the snakes (0 elsewhere).
void planarity_fields(const SurfaceMesh& mesh, const std::vector<SnakeCurve>& snakes, double ball,
                      double reach, VertexData<double>& p, VertexData<double>& energy) {
  std::vector<Vertex> seeds;
  for (const SnakeCurve& snake : snakes) {
    for (const ClosestPoint& s : snake.snaxels) seeds.push_back(nearest_vertex(mesh, s.point));
  }
  BoundedDijkstra dijkstra(mesh);
  std::vector<Vertex> band;
  for (const Reached& r : dijkstra.run(seeds, reach)) band.push_back(r.vertex);
  const FeatureMatrix f = texture_features(
      mesh, {.radius = ball,
             .features = {FeatureId{Measure::Integral, LocalProperty::Planarity, 2}},
             .vertices = band});
  std::vector<double> magnitudes(band.size());
  for (std::size_t i = 0; i < band.size(); ++i)
    magnitudes[i] = std::abs(f.values(Eigen::Index(i), 0));
  const double p99 = detail::quantile(magnitudes, 0.99);
  const double scale = p99 > 0 ? p99 : 1.0;
  for (std::size_t i = 0; i < band.size(); ++i) {
    const double value = f.values(Eigen::Index(i), 0) / scale;
    p[band[i]] = value;
    energy[band[i]] = -(value > 0 ? 1 : -1) * value * value;
  }
}

class BoundaryTracer {
 public:
  BoundaryTracer(const SurfaceMesh& mesh, std::span<const int> labels, double radius,
                 const ReliefBoundaryOptions& options)
      : mesh_(mesh),
        labels_(labels),
        radius_(radius),
        options_(options),
        surface_(mesh),
        normals_(vertex_normals(mesh)),
        classification_(classification_energy(mesh, labels)) {}

  ReliefBoundary run(const std::vector<Curve>& contours) {
    auto start = Clock::now();
    const double segment = options_.coarse_segment > 0  ? options_.coarse_segment
                           : options_.relief_height > 0 ? 0.9 * options_.relief_height
                                                        : 0.5 * radius_;
    std::vector<SnakeCurve> snakes;
    for (const Curve& contour : contours) {
      snakes.push_back(initial_snake(mesh_, surface_, contour, segment));
    }
    const std::vector<bool> holes = hole_contours(mesh_, snakes);
    for (std::size_t k = 0; k < snakes.size(); ++k) {
      result_.sides.push_back(!snakes[k].closed ? relief_side(snakes[k])
                              : holes[k]        ? SnakeSide::Outside
                                                : SnakeSide::Enclosed);
      if (!holes[k]) check_on_background(snakes[k], k);
    }
    result_.coarse_reports.resize(snakes.size());
    detail::evolve_apart(snakes, result_.sides,
                         [&](std::size_t k, SnakeCurve& snake, std::span<const SnakeCurve> others) {
                           // The halo fills narrow holes: a contour in one that lies mostly
                           // on relief labels has no edge of them to move to, and would run
                           // out over the relief; it is left to the optimisation.
                           if (holes[k] && 2 * on_relief(snake).length > curve_length(snake)) {
                             result_.coarse_reports[k] = {.converged = true};
                             return;
                           }
                           result_.coarse_reports[k] =
                               coarse(snake, result_.sides[k], segment, others);
                         });
    result_.coarse = std::move(snakes);
    if (options_.pinch_gap > 0) split_pinched(segment);
    result_.coarse_seconds = seconds_since(start);
    start = Clock::now();
    result_.relief_height = options_.relief_height > 0 ? options_.relief_height : estimate_height();
    result_.height_estimated = !(options_.relief_height > 0);
    optimise();
    result_.optimisation_seconds = seconds_since(start);
    return std::move(result_);
  }

 private:
  EvolutionReport coarse(SnakeCurve& snake, SnakeSide side, double segment,
                         std::span<const SnakeCurve> others) const {
    TensionEnergy tension(options_.tension);
    BendingEnergy bending(options_.bending);
    DeflationEnergy deflation(options_.deflation);
    FieldEnergy feature(options_.classification, mesh_, classification_);
    const std::vector<EnergyTerm*> terms{&tension, &bending, &deflation, &feature};
    return evolve_snake(snake, mesh_, surface_, normals_, terms,
                        {.segment_length = segment,
                         .side = side,
                         .max_iterations = options_.max_iterations,
                         .obstacles = others});
  }

  /// Splits the enclosing coarse contours that pinched themselves between two reliefs
  /// (snake/pinch_split.h; a part is kept when most of the vertices it encloses, at least
  /// kMinPartVertices, are classified relief), and evolves the parts on, apart from the
  /// others; each part's report counts its contour's iterations and seconds before the split.
  void split_pinched(double segment) {
    std::vector<SnakeCurve> snakes;
    std::vector<SnakeSide> sides;
    std::vector<EvolutionReport> reports;
    std::vector<bool> parts;
    auto background = [&](const Vec3& p) {
      return interpolate(mesh_, classification_, surface_.closest(p).point) < 0;
    };
    auto keep = [&](const SnakeCurve& part) {
      const std::vector<int> inside =
          contour_region(mesh_, {part}, std::array{SnakeSide::Enclosed});
      std::size_t enclosed = 0, relief = 0;
      for (std::size_t i = 0; i < inside.size(); ++i) {
        enclosed += inside[i] != 0;
        relief += inside[i] != 0 && labels_[i] != 0;
      }
      return relief >= kMinPartVertices && 2 * relief >= enclosed;
    };
    for (std::size_t k = 0; k < result_.coarse.size(); ++k) {
      std::vector<SnakeCurve> split{result_.coarse[k]};
      if (result_.sides[k] == SnakeSide::Enclosed) {
        split = split_pinches(result_.coarse[k], mesh_, normals_, options_.pinch_gap * segment,
                              background, keep);
      }
      for (SnakeCurve& part : split) {
        parts.push_back(split.size() > 1);
        snakes.push_back(std::move(part));
        sides.push_back(result_.sides[k]);
        reports.push_back(result_.coarse_reports[k]);
      }
    }
    if (snakes.size() == result_.coarse.size()) return;
    detail::evolve_apart(snakes, sides,
                         [&](std::size_t k, SnakeCurve& snake, std::span<const SnakeCurve> others) {
                           if (!parts[k]) return;
                           snake = resample(surface_, snake, segment);
                           const EvolutionReport on = coarse(snake, sides[k], segment, others);
                           reports[k] = {.iterations = reports[k].iterations + on.iterations,
                                         .converged = on.converged,
                                         .moves = on.moves,
                                         .seconds = reports[k].seconds + on.seconds};
                         });
    result_.coarse = std::move(snakes);
    result_.sides = std::move(sides);
    result_.coarse_reports = std::move(reports);
  }

  /// How much of a snake lies on surface classified relief: in all, and its longest stretch
  /// (sampled every half mean edge length).
  struct OnRelief {
    double length = 0, longest = 0;
  };
  OnRelief on_relief(const SnakeCurve& snake) const {
    const double spacing = 0.5 * mean_edge_length(mesh_);
    OnRelief on;
    double run = 0, first = -1;  // first: the stretch the curve starts with
    const std::size_t segments = snake.closed ? snake.size() : snake.size() - 1;
    for (std::size_t i = 0; i < segments; ++i) {
      const Vec3& a = snake.position(i);
      const Vec3 ab = snake.position(snake.next(i)) - a;
      const int samples = std::max(1, int(std::ceil(ab.norm() / spacing)));
      for (int j = 0; j < samples; ++j) {
        const ClosestPoint q =
            surface_.closest(a + (j + 0.5) / samples * ab, snake.snaxels[i].point.face);
        if (interpolate(mesh_, classification_, q.point) > 0) {
          run += ab.norm() / samples;
          on.length += ab.norm() / samples;
          on.longest = std::max(on.longest, run);
        } else {
          if (first < 0) first = run;
          run = 0;
        }
      }
    }
    if (snake.closed && first > 0) on.longest = std::max(on.longest, first + run);  // wraps
    return on;
  }

  /// Refuses a contour around the relief, or an open one, that runs over surface classified
  /// relief for more than the texture radius: it crosses the relief (or lies within the
  /// classifier's halo round it), and the coarse snake, on labels that are relief all the way
  /// in, would run across the relief. Shorter stretches are specks and the halo's edge.
  void check_on_background(const SnakeCurve& snake, std::size_t k) const {
    const double longest = on_relief(snake).longest;
    if (longest > radius_) {
      throw InvalidInput(fmt::format(
          "contour {} runs over {:.3g} of surface classified as relief, more than the texture "
          "radius {:.3g}: it crosses the relief or comes within the classification's halo "
          "round it; draw it on the background, clear of the relief",
          k, longest, radius_));
    }
  }

  /// The side of an open snake with more relief, by the classification sampled across it at
  /// 1, 2, 4 and 8 texture radii.
  SnakeSide relief_side(const SnakeCurve& snake) const {
    const double r = radius_;
    return detail::side_scoring_more(snake, mesh_, surface_, normals_, {r, 2 * r, 4 * r, 8 * r},
                                     [&](std::size_t, const SnaxelFrame&, const ClosestPoint& q) {
                                       return interpolate(mesh_, classification_, q.point);
                                     });
  }

  double estimate_height() const {
    try {
      return std::abs(
          estimate_relief_step(result_.coarse, mesh_, labels_, normals_, 2 * radius_).height);
    } catch (const InvalidInput&) {
      throw InvalidInput(
          "the relief height cannot be estimated: no coarse contour ends near both classes "
          "(give --relief-height)");
    }
  }

  void optimise() {
    OptimisedContours optimised =
        optimise_contours(mesh_, surface_, normals_, result_.coarse, result_.sides,
                          result_.relief_height, options_.optimisation);
    result_.optimised = std::move(optimised.curves);
    result_.final_reports = std::move(optimised.reports);
    result_.wall = std::move(optimised.wall);
    result_.foot = estimate_foot(mesh_, normals_, result_.optimised, result_.sides,
                                 result_.relief_height, options_.foot);
    result_.final = move_across(mesh_, surface_, normals_, result_.optimised, result_.sides,
                                result_.foot.shift, mean_edge_length(mesh_));
  }

  const SurfaceMesh& mesh_;
  std::span<const int> labels_;
  double radius_;
  const ReliefBoundaryOptions& options_;
  ClosestPointQuery surface_;
  VertexData<Vec3> normals_;
  VertexData<double> classification_;
  ReliefBoundary result_;
};

}  // namespace

OptimisedContours optimise_contours(const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                                    const VertexData<Vec3>& normals,
                                    const std::vector<SnakeCurve>& snakes,
                                    std::span<const SnakeSide> sides, double relief_height,
                                    const ContourOptimisationOptions& options) {
  const double h = relief_height;
  if (!(h > 0)) throw InvalidInput(fmt::format("relief height {} is not positive", h));
  const double reach = options.reach * h, ball = options.ball * h;
  if (!(reach > 0) || !std::isfinite(reach) || !(ball > 0) || !std::isfinite(ball) ||
      !(options.wall_reach > 0) || !std::isfinite(options.wall_reach)) {
    throw InvalidInput(
        fmt::format("the attraction's reaches ({} h, {} h after the move onto the wall) and the "
                    "planarity balls' radius ({} h) must be positive",
                    options.reach, options.wall_reach, options.ball));
  }
  if (sides.size() != snakes.size()) {
    throw InvalidInput(fmt::format("{} sides for {} snakes", sides.size(), snakes.size()));
  }
  double segment = 0;  // the snakes' longest mean segment
  for (const SnakeCurve& snake : snakes) {
    segment =
        std::max(segment, curve_length(snake) / double(std::max<std::size_t>(1, snake.size())));
  }
  const double edge = mean_edge_length(mesh);
  // A ball of under two mean edge lengths holds a handful of vertices: its integral planarity
  // is noise (the weak step's h / 2 is one edge length).
  const double radius = std::max(ball, kMinBallEdges * edge);
  OptimisedContours result;
  for (const SnakeCurve& snake : snakes) result.curves.push_back(resample(surface, snake, edge));
  result.reports.resize(snakes.size());
  // Optimises the curves marked in `which` with the attraction reaching `reach` and the
  // planarity computed round `near`.
  auto optimise = [&](double reach, const std::vector<SnakeCurve>& near,
                      const std::vector<bool>& which) {
    VertexData<double> p(mesh.n_vertices(), 0.0), energy(mesh.n_vertices(), 0.0);
    planarity_fields(mesh, near, radius, radius + reach + segment, p, energy);
    TensionEnergy tension(options.tension);
    BendingEnergy bending(options.bending);
    FieldEnergy feature(options.planarity, mesh, energy);
    AttractionEnergy attraction(options.attraction, mesh, surface, p, reach, 0.5 * edge);
    const std::vector<EnergyTerm*> terms{&tension, &bending, &feature, &attraction};
    detail::evolve_apart(result.curves, sides,
                         [&](std::size_t k, SnakeCurve& snake, std::span<const SnakeCurve> others) {
                           if (!which[k]) return;
                           const EvolutionReport r =
                               evolve_snake(snake, mesh, surface, normals, terms,
                                            {.segment_length = edge,
                                             .side = sides[k],
                                             .max_iterations = options.max_iterations,
                                             .obstacles = others});
                           EvolutionReport& total = result.reports[k];
                           total = {.iterations = total.iterations + r.iterations,
                                    .converged = r.converged,
                                    .moves = r.moves,
                                    .seconds = total.seconds + r.seconds};
                         });
  };
  optimise(reach, snakes, std::vector<bool>(snakes.size(), true));
  result.wall =
      move_onto_walls(mesh, surface, normals, result.curves, sides, h, edge, options.wall);
  if (result.wall.moved > 0) {
    std::vector<SnakeCurve> moved;
    for (std::size_t k = 0; k < snakes.size(); ++k) {
      if (result.wall.changed[k]) moved.push_back(result.wall.curves[k]);
    }
    result.curves = result.wall.curves;
    optimise(options.wall_reach * h, moved, result.wall.changed);
  }
  return result;
}

ReliefBoundary trace_relief_boundary(const SurfaceMesh& mesh, std::span<const int> labels,
                                     double texture_radius, const std::vector<Curve>& contours,
                                     const ReliefBoundaryOptions& options) {
  if (!(texture_radius > 0)) {
    throw InvalidInput(fmt::format("texture radius {} is not positive", texture_radius));
  }
  if (contours.empty()) throw InvalidInput("no initial contour");
  if (options.relief_height < 0 || options.coarse_segment < 0) {
    throw InvalidInput("the relief height and the coarse segment length must not be negative");
  }
  return BoundaryTracer(mesh, labels, texture_radius, options).run(contours);
}

}  // namespace reliefseg
