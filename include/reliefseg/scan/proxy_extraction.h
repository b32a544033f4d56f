#pragma once

#include <optional>
#include <span>
#include <string>

#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/relief/texture_period.h"

namespace reliefseg {

struct ProxyOptions {
  bool enabled = true;           ///< false: extract on the input whatever its resolution
  double edges_per_period = 12;  ///< the proxy's edge length is the texture period over this
  /// A proxy is made when the input's mean edge length is under this times the proxy's.
  double finer_than = 0.75;
  int iterations = 10;  ///< remeshing rounds (parts/fs_remeshing.h)
};

/// Whether the extraction ran on a proxy of the input, and why.
struct ProxyUse {
  TexturePeriod period;             ///< measured on the input's background spots
  double input_edge = 0;            ///< the input's mean edge length
  double edge = 0;                  ///< the proxy's edge length wanted; 0 when none was made
  std::optional<SurfaceMesh> mesh;  ///< the proxy the extraction ran on, when one did
  std::string reason;               ///< why the extraction ran on the input
  double remeshing_seconds = 0;     ///< making the proxy, its closest-point tree included
};

/// A relief extraction of the input, found on the input or on a proxy of it.
struct ScanExtraction {
  /// labels, cut, boundary.final and the counts of the region are the input's; with a proxy,
  /// the classification, the smoothed mesh and the contours of the earlier phases are the
  /// proxy's (positions in the same model units).
  ReliefExtraction relief;
  ProxyUse proxy;
};

/// The relief extraction of a scan of any resolution (issue 33): the texture, the relief and
/// the contours have a size in model units, but every default of extract_relief is in mean
/// edge lengths of the mesh (r = 8 edges, the smoothing's iterations, the snakes' steps), which
/// were chosen on scans of about 9 edges a texture period. A finer scan shrinks them against
/// the texture (at 1M vertices of the bird scene r is 0.2 periods and neither approach finds
/// the relief) and costs in proportion to its vertices.
/// So the texture period P is measured on the input's background spots
/// (relief/texture_period.h); when the input's mean edge is under `finer_than` times
/// P / edges_per_period, the input is remeshed isotropically (parts/fs_remeshing.h, uniform:
/// w = 0) to that edge length, the spots and contours (points in model units) are resolved on
/// that proxy, extract_relief runs there, and its final contours are carried back onto the
/// input (each snaxel to its closest input point) and the input is cut along them
/// (cut_relief_out). The boundary is then as exact as the proxy's edge, P / edges_per_period.
/// Without background spots or a measured period, for an input no finer than that, a proxy
/// under kMinTargetFaces faces, a spot that covers no vertex of the proxy, or with
/// `proxy.enabled` false, this is extract_relief on the input (`proxy.reason` says why).
/// \throw InvalidInput for edges_per_period or finer_than not positive or iterations < 1, as
///        resolve_spots and check_curves on the input, or as extract_relief.
ScanExtraction extract_relief_from_scan(const SurfaceMesh& mesh,
                                        const std::optional<TrainingSpots>& spots,
                                        std::span<const Curve> contours,
                                        const ExtractionOptions& options = {},
                                        const ProxyOptions& proxy = {});

}  // namespace reliefseg
