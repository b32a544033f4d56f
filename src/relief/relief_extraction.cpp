#include "reliefseg/relief/relief_extraction.h"

#include <algorithm>
#include <chrono>

#include "relief_detail.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/relief/contour_region.h"

namespace reliefseg {

ReliefExtraction extract_relief(const SurfaceMesh& mesh, const SpotVertices& spots,
                                const std::vector<Curve>& contours,
                                const ExtractionOptions& options) {
  ReliefExtraction result;
  result.classification = classify_relief(mesh, spots, options.classification);
  if (options.classification.progress) options.classification.progress("moving the snakes");
  result.boundary = trace_relief_boundary(mesh, result.classification.labels,
                                          result.classification.radius, contours, options.boundary);
  if (options.classification.progress) options.classification.progress("cutting the relief out");
  const auto start = std::chrono::steady_clock::now();
  const VertexData<double> distance =
      signed_contour_distance(mesh, result.boundary.final, result.boundary.sides);
  result.labels.resize(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) result.labels[v.idx()] = distance[v] >= 0;  // as the cut
  const std::size_t inside = std::size_t(std::count(result.labels.begin(), result.labels.end(), 1));
  if (inside == 0) {
    throw InvalidInput(
        "the contours collapsed: they enclose no vertex (start them around the "
        "relief, on the background)");
  }
  if (inside == mesh.n_vertices()) {
    throw InvalidInput("the contours enclose the whole mesh: no background is left");
  }
  const Regions regions = label_regions(mesh, result.labels);
  std::vector<char> seen(regions.count, 0);
  for (Vertex v : mesh.vertices()) {
    if (result.labels[v.idx()] && !seen[regions.vertex_region[v]]) {
      seen[regions.vertex_region[v]] = 1;
      ++result.relief_components;
    }
  }
  result.cut = cut_along_zero_set(mesh, distance);
  result.region_seconds = detail::seconds_since(start);
  return result;
}

}  // namespace reliefseg
