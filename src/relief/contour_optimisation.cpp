#include "reliefseg/relief/contour_optimisation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "relief_detail.h"
#include "reliefseg/core/annotations.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

namespace {

/// The smallest radius of the planarity balls, in mean edge lengths: a ball of under two holds
/// a handful of vertices, and its integral planarity is noise.
constexpr double kMinBallEdges = 2;

/// The normalised integral planarity P over balls of radius `ball`, and E_f^o = -sign(P) P^2,
/// within `reach` of the curves (0 elsewhere).
struct PlanarityFields {
  VertexData<double> p, energy;

  PlanarityFields(const SurfaceMesh& mesh, std::span<const SnakeCurve> curves, double ball,
                  double reach)
      : p(mesh.n_vertices(), 0.0), energy(mesh.n_vertices(), 0.0) {
    std::vector<Vertex> seeds;
    for (const SnakeCurve& curve : curves) {
      for (const ClosestPoint& s : curve.snaxels) seeds.push_back(nearest_vertex(mesh, s.point));
    }
    BoundedDijkstra dijkstra(mesh);
    std::vector<Vertex> band;
    for (const Reached& r : dijkstra.run(seeds, reach)) band.push_back(r.vertex);
    const FeatureMatrix f = texture_features(
        mesh,
        {.radius = ball, .features = {FeatureId{Measure::Integral, LocalProperty::Planarity, 2}}},
        band);
    std::vector<double> values(f.values.col(0).begin(), f.values.col(0).end());
    detail::normalise_by_p99(values);
    for (std::size_t i = 0; i < band.size(); ++i) {
      p[band[i]] = values[i];
      energy[band[i]] = detail::step_energy(values[i]);
    }
  }
};

/// The optimisation's passes over some contours.
class Optimiser {
 public:
  Optimiser(const SurfaceContext& at, std::span<const Contour> contours, double h,
            const CoarseSpread& spread, const ContourOptimisationOptions& options)
      : at_(at), input_(contours), h_(h), spread_(spread), options_(options) {
    for (const Contour& c : contours) {
      // The contours' longest mean segment: the band of P covers one beyond the reach.
      segment_ = std::max(segment_,
                          curve_length(c.curve) / double(std::max<std::size_t>(1, c.curve.size())));
      result_.contours.push_back({resample(at.surface, c.curve, at.edge), c.side});
    }
    result_.reports.resize(contours.size());
    radius_ = std::max(options.ball * h, kMinBallEdges * at.edge);
  }

  OptimisedContours run() {
    pass(spread_.reach * h_, curves_of(input_), std::vector<bool>(input_.size(), true));
    result_.wall = move_onto_walls(at_, result_.contours, h_, spread_.halo, options_.wall);
    if (result_.wall.moved > 0) {
      std::vector<SnakeCurve> moved;
      for (std::size_t k = 0; k < result_.contours.size(); ++k) {
        if (result_.wall.changed[k]) moved.push_back(result_.wall.contours[k].curve);
      }
      result_.contours = result_.wall.contours;
      pass(options_.wall_reach * h_, moved, result_.wall.changed);
    }
    return std::move(result_);
  }

 private:
  /// Optimises the contours marked in `which`, the attraction reaching `reach` and the
  /// planarity computed round the curves `near`.
  void pass(double reach, std::span<const SnakeCurve> near, const std::vector<bool>& which) {
    const SurfaceMesh& mesh = at_.mesh;
    const PlanarityFields fields(mesh, near, radius_, radius_ + reach + segment_);
    TensionEnergy tension(options_.weights.tension);
    BendingEnergy bending(options_.weights.bending);
    DeflationEnergy deflation(options_.weights.deflation);
    FieldEnergy feature(options_.planarity, mesh, fields.energy);
    AttractionEnergy attraction(options_.attraction, mesh, at_.surface, fields.p, reach,
                                0.5 * at_.edge);
    std::vector<EnergyTerm*> terms{&tension, &bending, &feature, &attraction};
    if (options_.weights.deflation != 0) terms.push_back(&deflation);
    detail::evolve_apart(
        result_.contours, [&](std::size_t k, Contour& contour, std::span<const SnakeCurve> others) {
          if (!which[k]) return;
          detail::add_evolution(result_.reports[k],
                                detail::evolve_contour(contour, at_, terms, at_.edge,
                                                       options_.max_iterations, others));
        });
  }

  const SurfaceContext& at_;
  std::span<const Contour> input_;
  double h_;
  const CoarseSpread& spread_;
  const ContourOptimisationOptions& options_;
  double segment_ = 0, radius_ = 0;
  OptimisedContours result_;
};

}  // namespace

OptimisedContours optimise_contours(const SurfaceContext& at, std::span<const Contour> contours,
                                    double relief_height, const CoarseSpread& spread,
                                    const ContourOptimisationOptions& options) {
  const double h = relief_height;
  if (!(h > 0)) throw InvalidInput(fmt::format("relief height {} is not positive", h));
  const double reach = spread.reach * h, ball = options.ball * h;
  if (!(reach > 0) || !std::isfinite(reach) || !(ball > 0) || !std::isfinite(ball) ||
      !(options.wall_reach > 0) || !std::isfinite(options.wall_reach)) {
    throw InvalidInput(
        fmt::format("the attraction's reaches ({} h, {} h after the move onto the wall) and the "
                    "planarity balls' radius ({} h) must be positive",
                    spread.reach, options.wall_reach, options.ball));
  }
  return Optimiser(at, contours, h, spread, options).run();
}

void check_boundary_inputs(const SurfaceContext& at, std::span<const Curve> contours,
                           const BoundaryOptions& options) {
  if (contours.empty()) throw InvalidInput("no initial contour");
  check_curves(at.surface, std::vector<Curve>(contours.begin(), contours.end()));
  if (!(options.texture_radius >= 0) || !(options.relief_height >= 0)) {
    throw InvalidInput("the texture radius and the relief height must not be negative");
  }
  for (const auto& [value, name] : {std::pair{options.relief_height, "relief height"},
                                    std::pair{options.texture_radius, "texture radius"}}) {
    if (value > at.extent) {
      throw InvalidInput(
          fmt::format("the {} {:g} exceeds the mesh's extent ({:.4g}, the diagonal "
                      "of its bounding box)",
                      name, value, at.extent));
    }
  }
}

ReliefBoundary finish_boundary(const SurfaceContext& at, std::vector<Contour> coarse,
                               double relief_height, const CoarseSpread& spread,
                               const BoundaryOptions& options) {
  ReliefBoundary b{.coarse = std::move(coarse), .relief_height = relief_height};
  OptimisedContours optimised =
      optimise_contours(at, b.coarse, relief_height, spread, options.optimisation);
  b.optimised = std::move(optimised.contours);
  b.optimisation_reports = std::move(optimised.reports);
  b.wall = std::move(optimised.wall);
  b.foot = estimate_foot(at, b.optimised, relief_height, options.foot);
  b.final = move_across(at, b.optimised, b.foot.shift);
  return b;
}

}  // namespace reliefseg
