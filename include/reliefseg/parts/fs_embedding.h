#pragma once

#include <Eigen/Core>

#include "reliefseg/core/surface_mesh.h"
#include "reliefseg/core/surface_point.h"

namespace reliefseg {

using Vec6 = Eigen::Matrix<double, 6, 1>;

/// How the normals of the embedding are estimated.
enum class FsNormals {
  /// QuadricFit where a remeshing's triangles are at least 16 times the input's (its edges span
  /// 4 input edges, the fit's width) and w > 0, else OneRing: see fs_remesh. fs_embedding reads
  /// it as OneRing.
  Auto,
  OneRing,     ///< angle-weighted mean of the 1-ring's face normals
  QuadricFit,  ///< normal of a least-squares quadric height field over the 2-ring (noisy scans)
};

struct FsEmbeddingOptions {
  double sensitivity = 0.05;  ///< w, the weight of the normal (paper 001 §3: 0.03-0.1)
  FsNormals normals = FsNormals::Auto;
};

/// The feature-sensitive embedding x -> x_s = (x, w n) in R^6 of every vertex (paper 001 §3),
/// the model first scaled to a unit bounding box (longest side 1), so w means the same on every
/// model. Lengths measured between these points are large across sharp features and small along
/// them.
struct FsEmbedding {
  VertexData<Vec6> points;
  VertexData<Vec3> normals;    ///< unit normals n (zero at vertices with only degenerate faces)
  Vec3 origin = Vec3::Zero();  ///< the bounding box's minimum corner
  double scale = 1;            ///< 1 / the bounding box's longest side
  double sensitivity = 0;      ///< w
  FsNormals estimate = FsNormals::OneRing;  ///< how `normals` were estimated (never Auto)

  /// The R^6 point of a point on the surface: the barycentric combination of its face's corners
  /// (the input's piecewise linear surface in R^6).
  Vec6 point(const SurfaceMesh& mesh, const SurfacePoint& p) const;
  /// R^6 point of a position in model units with a unit normal.
  Vec6 point(const Vec3& position, const Vec3& normal) const;
};

/// \throw InvalidInput if the mesh has no faces, a zero-size bounding box or w < 0.
FsEmbedding fs_embedding(const SurfaceMesh& mesh, const FsEmbeddingOptions& options = {});

/// Length of every edge in R^6 (in units of the scaled model), for the geodesic solvers.
EdgeData<double> fs_edge_lengths(const SurfaceMesh& mesh, const FsEmbedding& embedding);

/// Area of the triangle (a, b, c) in R^6 (half the square root of the Gram determinant).
double triangle_area(const Vec6& a, const Vec6& b, const Vec6& c);

}  // namespace reliefseg
