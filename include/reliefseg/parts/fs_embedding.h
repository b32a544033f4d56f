#pragma once

#include <Eigen/Core>

#include "reliefseg/core/surface_mesh.h"
#include "reliefseg/core/surface_point.h"

namespace reliefseg {

using Vec6 = Eigen::Matrix<double, 6, 1>;

/// How the normals of the embedding are estimated.
enum class FsNormals {
  /// Patch where the input has at least 16 times the triangles a remeshing asks for and w > 0,
  /// else OneRing: see fs_remesh. fs_embedding reads it as OneRing.
  Auto,
  OneRing,     ///< angle-weighted mean of the 1-ring's face normals
  QuadricFit,  ///< normal of a least-squares quadric height field over the 2-ring (noisy scans)
  /// Area-weighted mean of the face normals within about patch_radius of the vertex: normals
  /// at a scale in model units, whatever the input's resolution (fine, noisy scans).
  Patch,
};

struct FsEmbeddingOptions {
  double sensitivity = 0.05;  ///< w, the weight of the normal (paper 001 §3: 0.03-0.1)
  FsNormals normals = FsNormals::Auto;
  /// For FsNormals::Patch, in model units; 0 lets fs_remesh take half its target edge.
  double patch_radius = 0;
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
  double patch_radius = 0;                  ///< FsNormals::Patch's radius, in model units

  /// The R^6 point of a point on the surface: the barycentric combination of its face's corners
  /// (the input's piecewise linear surface in R^6).
  Vec6 point(const SurfaceMesh& mesh, const SurfacePoint& p) const;
  /// R^6 point of a position in model units with a unit normal.
  Vec6 point(const Vec3& position, const Vec3& normal) const;
};

/// Patch normals sum the faces' area-weighted normals in a grid of cubes 2 patch_radius wide; a
/// vertex's normal is the trilinear blend of the 8 cubes whose centres surround it. Each cube's
/// faces are summed in two halves, split across the cube's dominant normal axis (the principal
/// axis of its normals' tensor), and a vertex takes the halves that face the blend of all of
/// them, or where that blend is under half their total (the halves cancel: the two sides of a
/// wall thinner than the radius), those that face its one-ring normal.
/// \throw InvalidInput if the mesh has no faces, a zero-size bounding box, w < 0, or Patch
///        normals with a radius that is not positive or under 2^-20 of the box's extent.
FsEmbedding fs_embedding(const SurfaceMesh& mesh, const FsEmbeddingOptions& options = {});

/// Length of every edge in R^6 (in units of the scaled model), for the geodesic solvers.
EdgeData<double> fs_edge_lengths(const SurfaceMesh& mesh, const FsEmbedding& embedding);

/// Area of the triangle (a, b, c) in R^6 (half the square root of the Gram determinant).
double triangle_area(const Vec6& a, const Vec6& b, const Vec6& c);

}  // namespace reliefseg
