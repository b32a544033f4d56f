#include "reliefseg/scan/proxy_extraction.h"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "detail/timing.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/parts/fs_remeshing.h"

namespace reliefseg {

namespace {

/// The proxy's edge length and face count.
struct ProxySize {
  double edge = 0;
  std::size_t faces = 0;
};

/// Triangles of edge `edge` that cover the mesh.
std::size_t faces_of_edge(const SurfaceMesh& mesh, double edge) {
  double area = 0;
  for (Face f : mesh.faces()) area += face_area(mesh, f);
  return std::size_t(std::llround(area / (std::sqrt(3.0) / 4 * edge * edge)));
}

/// The proxy the extraction should run on, or none (0 faces) with `use.reason` saying why it
/// runs on the input.
ProxySize proxy_size(const SurfaceMesh& mesh, const std::optional<SpotVertices>& spots,
                     const ProxyOptions& options, ProxyUse& use) {
  if (!options.enabled) {
    use.reason = "no proxy asked for";
    return {};
  }
  if (!spots || spots->background.empty()) {
    use.reason = "no background spots to measure the texture period on";
    return {};
  }
  use.period = estimate_texture_period(mesh, spots->background);
  if (!(use.period.period > 0)) {
    use.reason = "the background spots show no texture period";
    return {};
  }
  const double edge = use.period.period / options.edges_per_period;
  if (!(use.input_edge < options.finer_than * edge)) {
    use.reason = fmt::format(
        "the mesh is no finer than the texture needs (mean edge {:.3g}, texture period {:.3g})",
        use.input_edge, use.period.period);
    return {};
  }
  const std::size_t faces = faces_of_edge(mesh, edge);
  if (faces < kMinTargetFaces) {
    use.reason = fmt::format("a proxy of edge {:.3g} would have {} faces", edge, faces);
    return {};
  }
  return {edge, faces};
}

/// The contours with each snaxel moved to its closest point on `surface`.
std::vector<Contour> carried_onto(const ClosestPointQuery& surface,
                                  std::span<const Contour> contours) {
  std::vector<Contour> carried(contours.begin(), contours.end());
  for (Contour& c : carried) {
    for (ClosestPoint& s : c.curve.snaxels) s = surface.closest(s.position);
  }
  return carried;
}

/// The extraction on a proxy of `size`, cut out of `mesh` into `x`; false, with the reason in
/// `x.proxy`, if a spot covers no vertex of the proxy.
bool extract_on_proxy(const SurfaceMesh& mesh, const TrainingSpots& spots,
                      std::span<const Curve> contours, const ExtractionOptions& options,
                      const ProxyOptions& proxy, const ProxySize& size, ScanExtraction& x) {
  const auto start = detail::Clock::now();
  const ClosestPointQuery input(mesh);
  check_curves(input, std::vector<Curve>(contours.begin(), contours.end()));
  if (options.progress) options.progress("remeshing a proxy of the scan");
  FsRemeshing remeshed = fs_remesh(input, {.target_faces = size.faces,
                                           .embedding = {.sensitivity = 0},
                                           .iterations = proxy.iterations});
  x.proxy.remeshing_seconds = detail::seconds_since(start);
  std::optional<SpotVertices> on_proxy;
  try {
    on_proxy = resolve_spots(remeshed.mesh.mesh, spots);
  } catch (const InvalidInput& e) {
    x.proxy.reason = fmt::format("on the proxy, {}", e.what());
    return false;
  }
  x.proxy.edge = size.edge;
  x.proxy.mesh = std::move(remeshed.mesh.mesh);
  x.relief = extract_relief(*x.proxy.mesh, on_proxy, contours, options);
  if (!x.relief.failure) {
    x.relief.boundary.final = carried_onto(input, x.relief.boundary.final);
    cut_relief_out(mesh, x.relief);
  }
  return true;
}

}  // namespace

ScanExtraction extract_relief_from_scan(const SurfaceMesh& mesh,
                                        const std::optional<TrainingSpots>& spots,
                                        std::span<const Curve> contours,
                                        const ExtractionOptions& options,
                                        const ProxyOptions& proxy) {
  if (!(proxy.edges_per_period > 0) || !(proxy.finer_than > 0) || proxy.iterations < 1) {
    throw InvalidInput(fmt::format(
        "the proxy needs positive edges per period and finer-than ratio and at least one "
        "remeshing round (got {}, {}, {})",
        proxy.edges_per_period, proxy.finer_than, proxy.iterations));
  }
  ScanExtraction x;
  std::optional<SpotVertices> on_input;
  if (spots) on_input = resolve_spots(mesh, *spots);
  x.proxy.input_edge = mean_edge_length(mesh);
  const ProxySize size = proxy_size(mesh, on_input, proxy, x.proxy);
  if (size.faces > 0 && extract_on_proxy(mesh, *spots, contours, options, proxy, size, x)) {
    return x;
  }
  x.relief = extract_relief(mesh, on_input, contours, options);
  return x;
}

}  // namespace reliefseg
