#include "reliefseg/scan/proxy_extraction.h"

#include <vector>

#include "detail/timing.h"

namespace reliefseg {

namespace {

/// The contours with each snaxel moved to its closest point on `surface`.
std::vector<Contour> carried_onto(const ClosestPointQuery& surface,
                                  std::span<const Contour> contours) {
  std::vector<Contour> carried(contours.begin(), contours.end());
  for (Contour& c : carried) {
    for (ClosestPoint& s : c.curve.snaxels) s = surface.closest(s.position);
  }
  return carried;
}

/// The extraction on the proxy planned in `x.proxy`, cut out of the mesh of `input` into `x`;
/// false, with the reason in `x.proxy`, if a spot covers no vertex of the proxy.
bool extract_on_proxy(const ClosestPointQuery& input, const std::optional<TrainingSpots>& spots,
                      std::span<const Curve> contours, const ExtractionOptions& options,
                      const ProxyOptions& proxy, ScanExtraction& x) {
  if (options.progress) options.progress("remeshing a proxy of the scan");
  const std::optional<SpotVertices> on_proxy = make_proxy(input, spots, proxy, x.proxy);
  if (!x.proxy.mesh) return false;
  ExtractionOptions on_proxy_options = options;
  if (!(options.boundary.texture_radius > 0) && !(options.smoothed.texture_radius > 0)) {
    on_proxy_options.smoothed.texture_radius = x.proxy.radius;
  }
  x.relief = extract_relief(*x.proxy.mesh, on_proxy, contours, on_proxy_options);
  if (!x.relief.failure) {
    const auto carry = detail::Clock::now();
    x.relief.boundary.final = carried_onto(input, x.relief.boundary.final);
    cut_relief_out(input.mesh(), x.relief);
    x.proxy.carry_seconds = detail::seconds_since(carry);
  }
  return true;
}

}  // namespace

ScanExtraction extract_relief_from_scan(const SurfaceMesh& mesh,
                                        const std::optional<TrainingSpots>& spots,
                                        std::span<const Curve> contours,
                                        const ExtractionOptions& options,
                                        const ProxyOptions& proxy) {
  std::optional<SpotVertices> on_input;
  if (spots) on_input = resolve_spots(mesh, *spots);
  // Without spots, the period is measured beside the contours, on a context of the input
  // whose closest-point query then serves the proxy too.
  auto start = detail::Clock::now();
  std::optional<SurfaceContext> at;
  std::optional<TexturePeriod> beside;
  if (proxy.enabled && !on_input)
    beside = texture_period_beside(at.emplace(mesh, contours), contours);
  const double beside_seconds = detail::seconds_since(start);
  ScanExtraction x{.proxy = plan_proxy(mesh, on_input, proxy, beside)};
  x.proxy.period_seconds += beside_seconds;
  if (x.proxy.edge > 0) {
    start = detail::Clock::now();
    std::optional<ClosestPointQuery> own;
    const ClosestPointQuery& input = at ? at->surface : own.emplace(mesh);
    check_curves(input, std::vector<Curve>(contours.begin(), contours.end()));
    x.proxy.remeshing_seconds = detail::seconds_since(start);
    if (extract_on_proxy(input, spots, contours, options, proxy, x)) return x;
  }
  x.relief = extract_relief(mesh, on_input, contours, options);
  return x;
}

}  // namespace reliefseg
