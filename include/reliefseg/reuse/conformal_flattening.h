#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// How far a flattening is from an isometry, over its triangles weighted by their 3D area.
struct FlatteningDistortion {
  double area_p5 = 0, area_p95 = 0;  ///< chart area / 3D area, 5th and 95th percentiles
  double conformal_mean = 0;         ///< sigma1 / sigma2 of each triangle's map (1 = conformal)
  double conformal_max = 0;
};

/// Flattens one connected piece of faces by a least squares conformal map (Lévy, Petitjean, Ray
/// & Maillot 2002: the Cauchy-Riemann residual of each triangle's linear map, weighted by its
/// area, minimised with two far vertices pinned at their 3D distance apart; one sparse Cholesky
/// solve), scaled to the piece's 3D area and oriented as its faces (a triangle's corners run
/// counterclockwise in the chart). Writes the chart position of each of the piece's vertices into
/// `chart` (one entry per mesh vertex) and returns those vertices.
/// \throw InvalidInput if the system cannot be factorised (no face of the piece has an area).
std::vector<Vertex> conformal_flattening(const SurfaceMesh& mesh, std::span<const Face> faces,
                                         std::vector<Eigen::Vector2d>& chart);

/// The distortion of `chart` (one position per mesh vertex) over `faces`.
FlatteningDistortion flattening_distortion(const SurfaceMesh& mesh, std::span<const Face> faces,
                                           const std::vector<Eigen::Vector2d>& chart);

}  // namespace reliefseg
