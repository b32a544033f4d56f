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

/// The edge length of the proxy the extraction should run on, or 0 with `use.reason` saying
/// why it runs on the input.
double proxy_edge(const SurfaceMesh& mesh, const std::optional<SpotVertices>& spots,
                  const ProxyOptions& options, ProxyUse& use) {
  if (!options.enabled) {
    use.reason = "no proxy asked for";
    return 0;
  }
  if (!spots || spots->background.empty()) {
    use.reason = "no background spots to measure the texture period on";
    return 0;
  }
  use.period = estimate_texture_period(mesh, spots->background);
  if (!(use.period.period > 0)) {
    use.reason = "the background spots show no texture period";
    return 0;
  }
  const double edge = use.period.period / options.edges_per_period;
  if (!(use.input_edge < options.finer_than * edge)) {
    use.reason = fmt::format(
        "the mesh is no finer than the texture needs (mean edge {:.3g}, texture period {:.3g})",
        use.input_edge, use.period.period);
    return 0;
  }
  return edge;
}

/// Triangles of edge `edge` that cover the mesh.
std::size_t faces_of_edge(const SurfaceMesh& mesh, double edge) {
  double area = 0;
  for (Face f : mesh.faces()) area += face_area(mesh, f);
  return std::size_t(std::llround(area / (std::sqrt(3.0) / 4 * edge * edge)));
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
  const double edge = proxy_edge(mesh, on_input, proxy, x.proxy);
  const std::size_t faces = edge > 0 ? faces_of_edge(mesh, edge) : 0;
  if (edge > 0 && faces < kMinTargetFaces) {
    x.proxy.reason = fmt::format("a proxy of edge {:.3g} would have {} faces", edge, faces);
  }
  if (x.proxy.reason.empty()) {
    const auto start = detail::Clock::now();
    const ClosestPointQuery input(mesh);
    check_curves(input, std::vector<Curve>(contours.begin(), contours.end()));
    if (options.progress) options.progress("remeshing a proxy of the scan");
    FsRemeshing remeshed = fs_remesh(
        input,
        {.target_faces = faces, .embedding = {.sensitivity = 0}, .iterations = proxy.iterations});
    x.proxy.remeshing_seconds = detail::seconds_since(start);
    std::optional<SpotVertices> on_proxy;
    try {
      on_proxy = resolve_spots(remeshed.mesh.mesh, *spots);
    } catch (const InvalidInput& e) {
      x.proxy.reason = fmt::format("on the proxy, {}", e.what());
    }
    if (on_proxy) {
      x.proxy.edge = edge;
      x.proxy.mesh = std::move(remeshed.mesh.mesh);
      x.relief = extract_relief(*x.proxy.mesh, on_proxy, contours, options);
      if (!x.relief.failure) {
        x.relief.boundary.final = carried_onto(input, x.relief.boundary.final);
        cut_relief_out(mesh, x.relief);
      }
      return x;
    }
  }
  x.relief = extract_relief(mesh, on_input, contours, options);
  return x;
}

}  // namespace reliefseg
