#pragma once

#include <optional>
#include <string>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/relief/texture_period.h"

namespace reliefseg {

/// Mean edges a texture period of the scans the relief pipeline's defaults (in mean edges) were
/// chosen on: the catalogue's 4 mm textures at 60k vertices.
inline constexpr double kTunedEdgesPerPeriod = 9;

struct ProxyOptions {
  bool enabled = true;           ///< false: work on the input whatever its resolution
  double edges_per_period = 12;  ///< the proxy's edge length is the texture period over this
  /// A proxy is made when the input's mean edge length is under this times the proxy's.
  double finer_than = 0.75;
  int iterations = 10;  ///< remeshing rounds (parts/fs_remeshing.h)
};

/// Whether the work ran on a proxy of the input, and why.
struct ProxyUse {
  TexturePeriod period;  ///< measured on the input's background spots, or beside its contours
  /// "the background spots" or "the background beside the contours"; empty when not measured
  std::string period_from;
  double input_edge = 0;  ///< the input's mean edge length
  double edge = 0;        ///< the proxy's edge length wanted; 0 when none was made
  /// The smoothing approach's r on the proxy where the caller gives no r:
  /// kDefaultRadiusEdges / kTunedEdgesPerPeriod periods, the defaults' r against the texture
  /// on the scans they were chosen on (8 of the proxy's edges are 0.67 periods: too little
  /// smoothing to leave a step the snake settles on). The classification keeps 8 edges, which
  /// scores higher on the catalogue at 1M (docs/large_scans.md).
  double radius = 0;
  std::optional<SurfaceMesh> mesh;  ///< the proxy the work ran on, when one did
  std::string reason;               ///< why the work ran on the input
  /// Measuring the period (beside the contours: their context and discs included)
  double period_seconds = 0;
  double remeshing_seconds = 0;  ///< making the proxy, the input's closest-point tree included
  /// Carrying the result back onto the input: the classification's values, or the
  /// extraction's contours and the cut of the input along them.
  double carry_seconds = 0;
};

/// Decides whether a scan should be worked on a proxy (issue 33): every default of the relief
/// pipeline is in mean edge lengths (r = 8 edges, the smoothing's iterations, the snakes'
/// steps), chosen on scans of about 9 edges a texture period, so a finer scan shrinks them
/// against the texture and costs in proportion to its vertices. The texture period P is
/// measured on the background spots (`on_input`: the spots resolved on `mesh`, nullopt for
/// none), or without them is `beside_contours`, read beside the contours
/// (texture_period_beside, relief/texture_period.h); a proxy of edge P / edges_per_period is
/// wanted when the input's mean edge is under `finer_than` times that. Returns the period and
/// the input's edge, and `edge` > 0 when a proxy is wanted; otherwise `edge` 0 and `reason`
/// saying why the work runs on the input: no proxy asked for, no background to measure on or
/// no period measured there, an input no finer than that, or a proxy under kMinTargetFaces
/// faces.
/// \throw InvalidInput for edges_per_period or finer_than not positive or iterations < 1.
ProxyUse plan_proxy(const SurfaceMesh& mesh, const std::optional<SpotVertices>& on_input,
                    const ProxyOptions& options = {},
                    const std::optional<TexturePeriod>& beside_contours = std::nullopt);

/// Remeshes the mesh of `input` isotropically (parts/fs_remeshing.h, uniform: w = 0) to the
/// edge `use.edge` planned by plan_proxy, keeps the proxy in `use.mesh` (and the time taken,
/// the tree's included), and returns `spots` (centres in model units) resolved on it, nullopt
/// for none; when a spot covers no vertex of the proxy, keeps no proxy (`use.mesh` empty,
/// `use.edge` 0) and says so in `use.reason`.
std::optional<SpotVertices> make_proxy(const ClosestPointQuery& input,
                                       const std::optional<TrainingSpots>& spots,
                                       const ProxyOptions& options, ProxyUse& use);

}  // namespace reliefseg
