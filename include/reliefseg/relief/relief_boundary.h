#pragma once

#include <span>
#include <vector>

#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg {

struct ReliefBoundaryOptions {
  double relief_height = 0;   ///< h, model units; 0 = estimated from the coarse contours
  double coarse_segment = 0;  ///< coarse segment length; 0 = 0.9 h if h is given, else r / 2
  double tension = 1;         ///< weights of the energy terms (snake/energy_terms.h)
  double bending = 0.3;
  double deflation = 1;       ///< coarse phase only
  double classification = 3;  ///< eq. 14, coarse phase
  double planarity = 1;       ///< eq. 15, optimisation phase
  double attraction = 1;      ///< eq. 16, optimisation phase
  int max_iterations = 400;   ///< per phase and contour
};

/// The relief boundary found by the two snake phases of the classification approach.
struct ReliefBoundary {
  std::vector<SnakeCurve> coarse;  ///< after the coarse evolution, one per contour
  std::vector<SnakeCurve> final;   ///< after the contour optimisation
  std::vector<SnakeSide> sides;    ///< the side each snake moved into
  std::vector<EvolutionReport> coarse_reports, final_reports;
  double relief_height = 0;  ///< h used (estimated or given), model units
  bool height_estimated = false;
  double coarse_seconds = 0, optimisation_seconds = 0;
};

/// Moves each initial contour to the relief boundary (paper 000 §4.3): the contour is snapped
/// and joined on the surface (snake/snake_curve.h); the coarse evolution uses the
/// classification energy E_f^c (eq. 14) with deflation, tension and bending, at the coarse
/// segment length; h is then estimated from the step across the coarse contours
/// (relief/relief_height.h) unless given; the contour optimisation resamples to the mean edge
/// length and uses E_f^o (eq. 15) on the integral planarity P over geodesic balls of radius h
/// (texture/texture_features.h, computed only within 2 h plus a segment of the coarse contours,
/// normalised by its 99th percentile of |P|) and the attraction E_a (eq. 16) with reach h,
/// without deflation. A closed contour moves into the side it encloses; an open one into the
/// side where the classification finds more relief. Vertex normals are angle weighted.
/// \throw InvalidInput for an unusable contour (snake/snake_curve.h), labels that are not one
///        0/1 per vertex, a non-positive texture radius, or a height that cannot be estimated.
ReliefBoundary trace_relief_boundary(const SurfaceMesh& mesh, std::span<const int> labels,
                                     double texture_radius, const std::vector<Curve>& contours,
                                     const ReliefBoundaryOptions& options = {});

}  // namespace reliefseg
