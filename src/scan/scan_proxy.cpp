#include "reliefseg/scan/scan_proxy.h"

#include <fmt/format.h>

#include <cmath>

#include "detail/timing.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/parts/fs_remeshing.h"
#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

namespace {

/// Triangles of edge `edge` that cover the mesh.
std::size_t faces_of_edge(const SurfaceMesh& mesh, double edge) {
  return std::size_t(std::llround(surface_area(mesh) / (std::sqrt(3.0) / 4 * edge * edge)));
}

}  // namespace

ProxyUse plan_proxy(const SurfaceMesh& mesh, const std::optional<SpotVertices>& on_input,
                    const ProxyOptions& options,
                    const std::optional<TexturePeriod>& beside_contours) {
  if (!(options.edges_per_period > 0) || !(options.finer_than > 0) || options.iterations < 1) {
    throw InvalidInput(fmt::format(
        "the proxy needs positive edges per period and finer-than ratio and at least one "
        "remeshing round (got {}, {}, {})",
        options.edges_per_period, options.finer_than, options.iterations));
  }
  ProxyUse use;
  use.input_edge = mean_edge_length(mesh);
  if (!options.enabled) {
    use.reason = "no proxy asked for";
    return use;
  }
  const bool spots = on_input && !on_input->background.empty();
  if (!spots && !beside_contours) {
    use.reason = "no background spots to measure the texture period on";
    return use;
  }
  const auto start = detail::Clock::now();
  use.period_from = spots ? "the background spots" : "the background beside the contours";
  use.period = spots ? estimate_texture_period(mesh, on_input->background) : *beside_contours;
  use.period_seconds = detail::seconds_since(start);
  if (!(use.period.period > 0)) {
    use.reason = "no texture period measured on " + use.period_from;
    return use;
  }
  const double edge = use.period.period / options.edges_per_period;
  if (!(use.input_edge < options.finer_than * edge)) {
    use.reason = fmt::format(
        "the mesh is no finer than the texture needs (mean edge {:.3g}, texture period {:.3g})",
        use.input_edge, use.period.period);
    return use;
  }
  if (const std::size_t faces = faces_of_edge(mesh, edge); faces < kMinTargetFaces) {
    use.reason = fmt::format("a proxy of edge {:.3g} would have {} faces", edge, faces);
    return use;
  }
  use.edge = edge;
  use.radius = kDefaultRadiusEdges / kTunedEdgesPerPeriod * use.period.period;
  return use;
}

std::optional<SpotVertices> make_proxy(const ClosestPointQuery& input,
                                       const std::optional<TrainingSpots>& spots,
                                       const ProxyOptions& options, ProxyUse& use) {
  const auto start = detail::Clock::now();
  FsRemeshing remeshed = fs_remesh(input, {.target_faces = faces_of_edge(input.mesh(), use.edge),
                                           .embedding = {.sensitivity = 0},
                                           .iterations = options.iterations});
  use.remeshing_seconds += detail::seconds_since(start);
  try {
    std::optional<SpotVertices> on_proxy;
    if (spots) on_proxy = resolve_spots(remeshed.mesh.mesh, *spots);
    use.mesh = std::move(remeshed.mesh.mesh);
    return on_proxy;
  } catch (const InvalidInput& e) {
    use.reason = fmt::format("on the proxy, {}", e.what());
    use.edge = 0;
    return std::nullopt;
  }
}

}  // namespace reliefseg
