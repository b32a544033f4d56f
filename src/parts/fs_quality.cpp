#include "reliefseg/parts/fs_quality.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "detail/statistics.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

namespace {

Distribution distribution(std::vector<double> values) {
  if (values.empty()) return {};
  Distribution d;
  d.mean = std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
  d.min = *std::min_element(values.begin(), values.end());
  d.max = *std::max_element(values.begin(), values.end());
  d.p5 = detail::quantile(values, 0.05);
  d.median = detail::quantile(values, 0.5);
  return d;
}

template <class V>
double triangle_quality(const V& a, const V& b, const V& c, double area) {
  const double sum = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return sum > 0 ? 4 * std::sqrt(3.0) * area / sum : 0.0;
}

/// The vertices, edge midpoints and face centroids of the mesh.
std::vector<Vec3> surface_samples(const SurfaceMesh& mesh) {
  std::vector<Vec3> samples(mesh.positions().raw());
  for (Edge e : mesh.edges()) {
    const Halfedge h = mesh.halfedge(e, 0);
    samples.push_back(0.5 *
                      (mesh.position(mesh.from_vertex(h)) + mesh.position(mesh.to_vertex(h))));
  }
  for (Face f : mesh.faces()) samples.push_back(face_centroid(mesh, f));
  return samples;
}

/// Largest distance from the points to the surface searched by `query`.
double largest_distance(const std::vector<Vec3>& points, const ClosestPointQuery& query) {
  double worst = 0;
#pragma omp parallel for reduction(max : worst) schedule(static)
  for (std::size_t i = 0; i < points.size(); ++i) {
    worst = std::max(worst, query.closest(points[i]).distance);
  }
  return worst;
}

}  // namespace

FsMeshQuality fs_mesh_quality(const SurfaceMesh& input, const FsMesh& fs) {
  return fs_mesh_quality(ClosestPointQuery(input), fs);
}

FsMeshQuality fs_mesh_quality(const ClosestPointQuery& query, const FsMesh& fs) {
  const SurfaceMesh& input = query.mesh();
  const SurfaceMesh& mesh = fs.mesh;
  std::vector<double> q6, q3, lengths;
  q6.reserve(mesh.n_faces());
  q3.reserve(mesh.n_faces());
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    const Vec6 &xa = fs.points[a], &xb = fs.points[b], &xc = fs.points[c];
    q6.push_back(triangle_quality(xa, xb, xc, triangle_area(xa, xb, xc)));
    q3.push_back(
        triangle_quality(mesh.position(a), mesh.position(b), mesh.position(c), face_area(mesh, f)));
  }
  for (Edge e : mesh.edges()) {
    const Halfedge h = mesh.halfedge(e, 0);
    lengths.push_back((fs.points[mesh.to_vertex(h)] - fs.points[mesh.from_vertex(h)]).norm());
  }
  FsMeshQuality out;
  out.quality_r6 = distribution(std::move(q6));
  out.quality_r3 = distribution(std::move(q3));
  out.edge_length_r6 = distribution(std::move(lengths));
  out.mean_edge_length = mean_edge_length(mesh);
  out.hausdorff = largest_distance(surface_samples(mesh), query);
  out.hausdorff_input_to_mesh = largest_distance(input.positions().raw(), ClosestPointQuery(mesh));
  return out;
}

}  // namespace reliefseg
