#pragma once

#include "reliefseg/parts/fs_remeshing.h"

namespace reliefseg {

/// The distortion of the map from R^6 back to R^3 around one vertex (paper 001 §4-5.2): a unit
/// circle of the feature-sensitive metric maps to an ellipse of the tangent plane with radii
/// lambda_min <= lambda_max <= 1 along d_min, d_max; lambda = 1 / sqrt(1 + w^2 k^2) for a
/// principal curvature k of the scaled model (eq. 1), so lambda_min is small where the surface
/// bends sharply in some direction.
struct VertexDistortion {
  double lambda_min = 1;
  double lambda_max = 1;
  Vec3 d_min = Vec3::Zero();  ///< unit, in the tangent plane (zero where undefined)
  Vec3 d_max = Vec3::Zero();  ///< unit, orthogonal to d_min in the tangent plane
  double radius_ratio = 1;    ///< rho = sqrt(area in R^3 / area in R^6) of the disk (eq. 6)

  /// The distortion along a tangent direction: |(lambda_min d_min d_min^T +
  /// lambda_max d_max d_max^T) t| for unit t projected to the tangent plane (eq. 3's term).
  double along(const Vec3& t) const;
};

struct MappingDistortionOptions {
  int rings = 2;  ///< n: the n-ring approximates the R^6 geodesic disk (the paper: 1-3)
};

/// Per vertex of a mesh with R^6 points (an FS mesh, or the input with its FsEmbedding's
/// points), the principal distortions from its n-ring (paper 001 §5.2): the
/// shortest paths in R^6 from the vertex to the ring's outer vertices (Dijkstra inside the
/// disk); along each, the ratio of its R^3 length to its R^6 length; lambda_min and d_min are
/// the smallest ratio and its direction projected to the tangent plane, lambda_max the
/// largest, d_max orthogonal to d_min. Lengths are in the scaled model's units (those of the
/// R^6 points). Vertices whose disk has no outer ring (a tiny component) keep the flat values.
/// \throw InvalidInput if rings < 1 or there is not one point per vertex.
VertexData<VertexDistortion> mapping_distortion(const SurfaceMesh& mesh,
                                                const VertexData<Vec6>& points,
                                                const MappingDistortionOptions& options = {});

/// The same on an FS mesh's own R^6 points.
inline VertexData<VertexDistortion> mapping_distortion(
    const FsMesh& fs, const MappingDistortionOptions& options = {}) {
  return mapping_distortion(fs.mesh, fs.points, options);
}

}  // namespace reliefseg
