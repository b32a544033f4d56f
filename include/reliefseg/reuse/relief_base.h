#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

struct ReliefBaseOptions {
  /// The background texture's period in model units; 0 measures it on the background
  /// (relief/texture_period.h).
  double texture_period = 0;
  /// The fit keeps the base's variations longer than this many periods and removes shorter ones
  /// (the cutoff wavelength of the thin-plate fit).
  double cutoff_periods = 4;
  /// Background vertices within this many periods of the relief give the fit no data: a
  /// labelling's boundary may leave some of the relief's foot outside.
  double margin_periods = 0.25;
  /// The fit solves for the relief and the background within this many cutoffs of it; farther
  /// background cannot move the base under the relief by much, and the solve's cost grows
  /// faster than its size.
  double reach_cutoffs = 1;
  /// The fit runs on the scan remeshed isotropically at edge cutoff / this (no finer than the
  /// scan): the base keeps no detail shorter than the cutoff, so its cost follows the
  /// relief's area, not the scan's vertex count.
  double fit_edges_per_cutoff = 8;
};

/// The surface a relief sits on, as if neither it nor the background's texture were there.
struct ReliefBase {
  /// per vertex: the fitted surface (the mesh's connectivity) over the relief and the background
  /// within the reach, the mesh itself beyond
  VertexData<Vec3> base;
  VertexData<double> height;      ///< signed distance above the base; 0 beyond reach
  double texture_period = 0;      ///< model units
  bool period_measured = false;   ///< measured on the background, not given
  double cutoff = 0;              ///< the fit's cutoff wavelength, model units
  std::size_t data_vertices = 0;  ///< background vertices the fit follows (beyond the margin)
  std::size_t fit_vertices = 0;   ///< vertices of the remeshed scan the fit solved for
  double background_rms = 0;      ///< RMS height of those vertices: the texture the fit removed
  /// What the fit's own checks cannot vouch for (a period measured from too few pairs), one
  /// sentence each; empty when nothing is in doubt.
  std::vector<std::string> problems;
  double seconds = 0;
};

/// The base under a segmented relief, the step before re-applying it to a new surface (paper
/// 000 §1; the paper's group later fitted a B-spline patch): the base B minimises
///     sum_background w_v |B(v) - x_v|^2 + lambda integral |Laplacian B|^2,
/// a thin-plate smoothing spline (w_v = 0 within the margin): the background's texture is
/// averaged to its mean level, and under the relief, where there are no data, the bending term
/// fills a fair surface meeting the background in position and tangent. B is piecewise linear
/// on a copy of the scan remeshed isotropically (parts/fs_remeshing.h) at edge cutoff /
/// `fit_edges_per_cutoff`, the relief included; each scan vertex reads it where the vertex
/// lies on that copy (its closest point). Solved twice: with the umbrella operator (uniform
/// weights, blind to the relief's walls under the fill), then with the cotangent Laplacian of
/// that first fit's surface (blind to the copy's density, which is higher under steep walls)
/// and w_v the area of v's faces projected onto it. lambda = (cutoff / (2 pi))^4 puts the
/// fit's cutoff at `cutoff_periods` texture periods in model units, whatever the resolution.
/// Two sparse Cholesky factorisations (Eigen) of the copy's size. Each vertex's base is its
/// closest point on the fitted surface, its height the signed distance to it, positive on the
/// side the faces' normals point to.
/// \throw InvalidInput if labels are not one per vertex, no vertex is relief, a piece of relief
///        has no background beyond the margin within reach, the options are not positive (the
///        period and margin may be 0), the period cannot be measured, or as fs_remesh (a
///        triangle soup, a mesh of zero area).
ReliefBase estimate_relief_base(const SurfaceMesh& mesh, std::span<const std::uint8_t> labels,
                                const ReliefBaseOptions& options = {});

/// The faces whose three corners are labelled relief, as a mesh of their own (input_vertex:
/// the mesh vertex each comes from; a vertex the faces meet at only is split in two).
/// \throw InvalidInput if labels are not one per vertex or no face has three relief corners.
BuiltMesh relief_faces(const SurfaceMesh& mesh, std::span<const std::uint8_t> labels);

/// The base under a relief mesh, vertex for vertex, and each vertex's height above it.
struct BaseUnder {
  SurfaceMesh base;  ///< the relief's connectivity, the base's positions
  std::vector<double> height;
};

/// For a relief mesh whose vertices lie on the surface `mesh` searches (relief_faces', or
/// extract's relief.ply, cut along its contours): each vertex takes the base and the height
/// interpolated at its closest point there.
BaseUnder base_under(const SurfaceMesh& relief, const ClosestPointQuery& mesh,
                     const ReliefBase& base);

}  // namespace reliefseg
