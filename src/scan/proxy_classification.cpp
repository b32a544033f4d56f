#include "reliefseg/scan/proxy_classification.h"

#include <array>
#include <cstdint>
#include <vector>

#include "detail/parallel.h"
#include "detail/timing.h"

namespace reliefseg {

namespace {

/// `on_proxy` carried onto the vertices of `mesh`: decision values and labels interpolated at
/// each vertex's closest point on the proxy, outliers moved to input vertices.
ReliefClassification carried_back(const SurfaceMesh& mesh, const SurfaceMesh& proxy,
                                  ReliefClassification on_proxy) {
  const ClosestPointQuery surface(proxy);
  const std::size_t n = mesh.n_vertices();
  Eigen::VectorXd decision(static_cast<Eigen::Index>(n));
  std::vector<int> labels(n);
  std::vector<Index> corner(n);  // the proxy corner nearest to each input vertex's closest point
  std::vector<double> distance(n);
  detail::ParallelErrors errors;
#pragma omp parallel
  {
    Face hint;  // the last answer: consecutive vertices lie near each other on a scan
#pragma omp for schedule(static)
    for (std::int64_t vi = 0; vi < std::int64_t(n); ++vi) {
      errors.run([&] {
        const std::size_t i = std::size_t(vi);
        const Vec3& p = mesh.position(Vertex(Index(i)));
        const ClosestPoint q = hint.is_valid() ? surface.closest(p, hint) : surface.closest(p);
        hint = q.point.face;
        const std::array<Vertex, 3> c = proxy.face_vertices(q.point.face);
        double value = 0, label = 0;
        int nearest = 0;
        for (int k = 0; k < 3; ++k) {
          value += q.point.bary[k] * on_proxy.decision_values[Eigen::Index(c[k].idx())];
          label += q.point.bary[k] * on_proxy.labels[c[k].idx()];
          if (q.point.bary[k] > q.point.bary[nearest]) nearest = k;
        }
        decision[Eigen::Index(i)] = value;
        labels[i] = label >= 0.5;
        corner[i] = c[nearest].idx();
        distance[i] = (p - proxy.position(c[nearest])).squaredNorm();
      });
    }
  }
  errors.rethrow();
  std::vector<std::size_t> outlier_at(proxy.n_vertices(), n);  // n: not an outlier or none yet
  std::vector<char> is_outlier(proxy.n_vertices(), 0);
  for (Vertex v : on_proxy.outliers) is_outlier[v.idx()] = 1;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t& best = outlier_at[corner[i]];
    if (is_outlier[corner[i]] && (best == n || distance[i] < distance[best])) best = i;
  }
  on_proxy.outliers.clear();
  for (std::size_t best : outlier_at) {
    if (best < n) on_proxy.outliers.push_back(Vertex(Index(best)));
  }
  on_proxy.labels = std::move(labels);
  on_proxy.decision_values = std::move(decision);
  return on_proxy;
}

}  // namespace

ScanClassification classify_scan(const SurfaceMesh& mesh, const TrainingSpots& spots,
                                 const ClassificationOptions& options, const ProxyOptions& proxy) {
  const SpotVertices on_input = resolve_spots(mesh, spots);
  ScanClassification x{.proxy = plan_proxy(mesh, on_input, proxy)};
  if (x.proxy.edge > 0) {
    const auto start = detail::Clock::now();
    if (options.progress) options.progress("remeshing a proxy of the scan");
    const ClosestPointQuery input(mesh);
    x.proxy.remeshing_seconds = detail::seconds_since(start);
    const std::optional<SpotVertices> on_proxy = make_proxy(input, spots, proxy, x.proxy);
    if (x.proxy.mesh) {
      ReliefClassification r = classify_relief(*x.proxy.mesh, *on_proxy, options);
      const auto carry = detail::Clock::now();
      x.classification = carried_back(mesh, *x.proxy.mesh, std::move(r));
      x.proxy.carry_seconds = detail::seconds_since(carry);
      return x;
    }
  }
  x.classification = classify_relief(mesh, on_input, options);
  return x;
}

}  // namespace reliefseg
