#pragma once

#include <array>
#include <vector>

#include "reliefseg/parts/mapping_distortion.h"

namespace reliefseg {

/// The dual graph of a mesh with a length on every pair of adjacent triangles. Face f's
/// neighbours are neighbours[3f + i] for its halfedges i = 0, 1, 2 (kInvalidIndex across the
/// boundary), at distance lengths[3f + i].
struct FaceGraph {
  std::vector<Index> neighbours;
  std::vector<double> lengths;
  std::size_t n_faces() const { return neighbours.size() / 3; }
};

struct TriangleDistanceOptions {
  double geodesic_weight = 0.15;        ///< c1 (the paper: 0.1-0.2)
  double curvature_weight = 0.8;        ///< c2 (the paper: 0.7-0.9); texture gets 1 - c1 - c2
  double convex_weight = 0.1;           ///< eta on convex edges (the paper: 0.1-0.2; 1 on concave)
  double sigmoid_threshold = 0.1;       ///< c of G (eq. 5; the paper: 0.5, see docs/partition.md)
  MappingDistortionOptions distortion;  ///< n of the n-ring disk
  /// Radius of the sampled neighbourhood each side of an edge (eq. 7), in the model's units:
  /// about a texture period where texture matters; 0 = 4 mean edge lengths of the FS mesh.
  double texture_radius = 0;
  double deviation_weight = 1;  ///< weight of the standard deviations in eq. 7's vectors
  /// Texture differences up to this many times their median over all pairs count as none
  /// (D_tex = max(0, |V_i - V_j| - floor x median)): the noise of the statistics inside one
  /// texture, which long paths would otherwise sum up. 0 = the paper's D_tex.
  double texture_floor = 0;
};

/// Where eq. 7's statistics are sampled: points of the surface with the two properties there
/// and the area each stands for, and which points are next to each other (the walk that
/// gathers a neighbourhood goes from point to neighbouring point).
struct TextureSamples {
  std::vector<Vec3> positions;
  std::vector<Eigen::Vector2d> values;  ///< (lambda_min, rho)
  std::vector<double> areas;
  /// Point i's neighbours are neighbours[offsets[i] .. offsets[i + 1]).
  std::vector<std::size_t> offsets;
  std::vector<Index> neighbours;
  std::size_t size() const { return positions.size(); }
};

/// The vertices of a finer mesh (the input, with its FsEmbedding's points), each with the
/// distortion of its own n-ring and a third of its faces' area; neighbours along edges. For a
/// texture finer than the FS mesh resolves: the FS mesh's triangles line up along such a
/// texture (a groove's valley and crest) and so alias it (docs/partition.md).
/// \throw InvalidInput as mapping_distortion.
TextureSamples input_texture_samples(const SurfaceMesh& mesh, const VertexData<Vec6>& points,
                                     const MappingDistortionOptions& options = {});

/// Means of the three terms over all adjacent pairs, before weighting (the paper's D-bars).
struct TriangleDistanceTerms {
  double geodesic = 0, curvature = 0, texture = 0;
};

struct TriangleDistances {
  FaceGraph graph;
  TriangleDistanceTerms mean_terms;
};

/// The distance between adjacent triangles of an FS mesh (paper 001 §5.2, eq. 2):
///   D = c1 D_geod / mean(D_geod) + c2 D_curv / mean(D_curv) + (1 - c1 - c2) D_tex / mean(D_tex)
/// - D_geod: centroid to the shared edge's midpoint to the other centroid (R^3).
/// - D_curv = eta G(1 - lambda_e) (eqs. 3-5), lambda_e the mean over the two vertices opposite
///   the edge of their distortion across it (VertexDistortion::along the direction orthogonal
///   to the edge), G(x) = 1 - cos(pi/2 min(x, c) / c): near 0 on smooth parts and 1 across
///   creases; eta = convex_weight on convex edges and 1 on concave ones (the minima rule).
/// - D_tex = |V_i - V_j| (eq. 7), V the area-weighted mean and weighted standard deviation of
///   lambda_min and of the radius ratio rho over the samples within texture_radius of each
///   triangle's centroid on its side of the edge, reached from the sample nearest the centroid
///   through such samples: by default the FS mesh's own triangles (the paper's choice; each
///   with the mean of its corners' distortion, and never the triangle across the edge), or the
///   given ones (input_texture_samples).
/// A term whose mean is negligible (below 1e-9: no curvature or no texture anywhere) contributes
/// nothing.
/// \throw InvalidInput if a weight is negative, c1 + c2 > 1, eta is outside (0, 1], c <= 0,
///        texture_radius < 0, or the samples are empty or inconsistent.
TriangleDistances triangle_distances(const FsMesh& fs, const TriangleDistanceOptions& options = {});
TriangleDistances triangle_distances(const FsMesh& fs, const TextureSamples& samples,
                                     const TriangleDistanceOptions& options = {});

}  // namespace reliefseg
