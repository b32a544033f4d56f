#pragma once

#include "reliefseg/relief/relief_classification.h"
#include "reliefseg/scan/scan_proxy.h"

namespace reliefseg {

/// A relief classification of the input, computed on the input or on a proxy of it.
struct ScanClassification {
  /// labels and decision_values per input vertex, outliers input vertices; with a proxy, the
  /// counts of training vertices, the kappas and the timings are the proxy's.
  ReliefClassification classification;
  ProxyUse proxy;
};

/// The relief classification of a scan of any resolution (issue 33), as
/// extract_relief_from_scan (scan/proxy_extraction.h) does it for the extraction: when
/// plan_proxy wants a proxy, classify_relief runs on it, and each input vertex takes the
/// decision value and the label (as 0/1, then rounded) interpolated at its closest point on
/// the proxy; each outlier of the proxy becomes the input vertex nearest to it among those
/// whose closest proxy corner it is. Otherwise, or when a spot covers no vertex of the proxy,
/// this is classify_relief on the input (`proxy.reason` says why).
/// \throw InvalidInput as plan_proxy, resolve_spots or classify_relief.
ScanClassification classify_scan(const SurfaceMesh& mesh, const TrainingSpots& spots,
                                 const ClassificationOptions& options = {},
                                 const ProxyOptions& proxy = {});

}  // namespace reliefseg
