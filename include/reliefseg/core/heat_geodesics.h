#pragma once

#include <memory>
#include <span>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

struct HeatGeodesicOptions {
  /// Heat flow time t = time_factor * h^2, h the mean edge length (Crane et al. 2013, §3.2.4:
  /// m = 1 is their recommendation; larger values smooth the distance).
  double time_factor = 1.0;
};

/// Geodesic distances by the heat method (Crane, Weischedel, Wardetzky 2013): heat flow
/// (M + tL)u = delta, normalised negative gradient X, Poisson equation L phi = div X.
/// Everything is intrinsic (cotangents, gradients and divergence from edge lengths alone), so
/// the caller's edge lengths (e.g. in R^6) give distances in that metric. Both systems are
/// factorised once (Eigen's sparse LDL^T) and reused for every query; queries are thread-safe.
/// Boundaries get the natural (Neumann) condition.
class HeatGeodesicSolver {
 public:
  /// Euclidean edge lengths. \throw SolverError if a factorisation fails.
  explicit HeatGeodesicSolver(const SurfaceMesh& mesh, const HeatGeodesicOptions& options = {});
  /// The caller's edge lengths (one per edge, finite, non-negative).
  /// \throw InvalidInput for bad lengths; SolverError if a factorisation fails.
  HeatGeodesicSolver(const SurfaceMesh& mesh, const EdgeData<double>& edge_lengths,
                     const HeatGeodesicOptions& options = {});
  ~HeatGeodesicSolver();
  HeatGeodesicSolver(HeatGeodesicSolver&&) noexcept;
  HeatGeodesicSolver& operator=(HeatGeodesicSolver&&) noexcept;

  /// Distance from the nearest source to every vertex, in the units of the edge lengths;
  /// +infinity on components without a source. \throw InvalidInput for a bad or empty source set.
  VertexData<double> distances(std::span<const Vertex> sources) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reliefseg
