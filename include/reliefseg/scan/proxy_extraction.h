#pragma once

#include <optional>
#include <span>

#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/scan/scan_proxy.h"

namespace reliefseg {

/// A relief extraction of the input, found on the input or on a proxy of it.
struct ScanExtraction {
  /// labels, cut, boundary.final and the counts of the region are the input's; with a proxy,
  /// the classification, the smoothed mesh and the contours of the earlier phases are the
  /// proxy's (positions in the same model units).
  ReliefExtraction relief;
  ProxyUse proxy;
};

/// The relief extraction of a scan of any resolution (issue 33): at 1M vertices of the bird
/// scene r = 8 edges is 0.2 texture periods and neither approach finds the relief on the scan
/// itself. The texture period is measured on the background spots, or without spots on the
/// background beside the closed contours (texture_period_beside, relief/texture_period.h). When
/// plan_proxy (scan/scan_proxy.h) wants a proxy, the scan is remeshed to it, the
/// spots and contours (points in model units) are resolved there, extract_relief runs there,
/// and its final contours are carried back onto the input (each snaxel to its closest input
/// point) and the input is cut along them (cut_relief_out); the boundary is then as exact as
/// the proxy's edge, P / edges_per_period. Otherwise, or when a spot covers no vertex of the
/// proxy, this is extract_relief on the input (`proxy.reason` says why).
/// \throw InvalidInput as plan_proxy, as resolve_spots and check_curves on the input, or as
///        extract_relief.
ScanExtraction extract_relief_from_scan(const SurfaceMesh& mesh,
                                        const std::optional<TrainingSpots>& spots,
                                        std::span<const Curve> contours,
                                        const ExtractionOptions& options = {},
                                        const ProxyOptions& proxy = {});

}  // namespace reliefseg
