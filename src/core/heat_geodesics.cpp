#include "reliefseg/core/heat_geodesics.h"

#include <fmt/format.h>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/topology.h"

namespace reliefseg {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Solver = Eigen::SimplicialLDLT<SparseMatrix>;
using Vec2 = Eigen::Vector2d;

/// A face laid out in the plane from its edge lengths: corner 0 at the origin, corner 1 on the
/// positive x axis, corner 2 above it, so the corners run counter-clockwise.
struct FaceLayout {
  std::array<Index, 3> v;
  std::array<Vec2, 3> p;
  std::array<double, 3> cot;  // cotangent of the angle at each corner
  double area = 0;
};

FaceLayout lay_out(const SurfaceMesh& mesh, Face f, const EdgeData<double>& lengths) {
  FaceLayout face;
  const Halfedge h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
  face.v = {mesh.from_vertex(h0).idx(), mesh.from_vertex(h1).idx(), mesh.from_vertex(h2).idx()};
  const double l01 = lengths[mesh.edge(h0)], l12 = lengths[mesh.edge(h1)],
               l20 = lengths[mesh.edge(h2)];
  if (!(l01 > 0)) return face;  // degenerate: zero area, no contribution
  const double x = (l01 * l01 + l20 * l20 - l12 * l12) / (2 * l01);
  const double y = std::sqrt(std::max(l20 * l20 - x * x, 0.0));
  face.p = {Vec2(0, 0), Vec2(l01, 0), Vec2(x, y)};
  face.area = 0.5 * l01 * y;
  if (!(face.area > 1e-14 * l01 * l01)) {
    face.area = 0;
    return face;
  }
  for (int i = 0; i < 3; ++i) {
    const Vec2 a = face.p[(i + 1) % 3] - face.p[i], b = face.p[(i + 2) % 3] - face.p[i];
    face.cot[i] = a.dot(b) / (2 * face.area);
  }
  return face;
}

}  // namespace

struct HeatGeodesicSolver::Impl {
  const SurfaceMesh& mesh;
  std::vector<FaceLayout> faces;
  Components components;
  std::vector<char> inert;  // vertices without a non-degenerate face
  Solver heat, poisson;
  EdgeData<double> lengths;
  HalfedgeData<std::uint8_t> corner_of_halfedge;  // 0, 1, 2 within its face

  Impl(const SurfaceMesh& m, const EdgeData<double>& l, const HeatGeodesicOptions& options)
      : mesh(m),
        components(connected_components(m)),
        inert(m.n_vertices(), 1),
        lengths(l),
        corner_of_halfedge(m, 0) {
    const std::size_t n = mesh.n_vertices();
    faces.reserve(mesh.n_faces());
    double length_sum = 0;
    for (Edge e : mesh.edges()) length_sum += lengths[e];
    const double h = mesh.n_edges() ? length_sum / double(mesh.n_edges()) : 1.0;

    // Cotangent of the angle opposite each halfedge, and lumped vertex areas.
    HalfedgeData<double> cot(mesh, 0.0);
    std::vector<double> mass(n, 0.0);
    for (Face f : mesh.faces()) {
      faces.push_back(lay_out(mesh, f, lengths));
      const FaceLayout& face = faces.back();
      Halfedge h = mesh.halfedge(f);  // from corner 0 to corner 1, opposite corner 2
      for (int i = 0; i < 3; ++i, h = mesh.next(h)) {
        corner_of_halfedge[h] = std::uint8_t(i);
        if (face.area == 0) continue;
        cot[h] = face.cot[(i + 2) % 3];
        mass[face.v[i]] += face.area / 3;
        inert[face.v[i]] = 0;
      }
    }
    const SparseMatrix L = cotan_laplacian(cot);
    double mass_sum = 0;
    for (Index v = 0; v < n; ++v) mass_sum += mass[v];
    // Inert vertices have an identity row in L and unit mass so both systems stay definite.
    Eigen::VectorXd M(Eigen::Index(n), 1);
    for (Index v = 0; v < n; ++v) M[v] = inert[v] ? 1.0 : mass[v];

    const double t = options.time_factor * h * h;
    // L is singular (constants) on every component: a tiny mass shift makes it definite.
    const double mean_mass = n ? mass_sum / double(n) : 1.0;
    SparseMatrix heat_matrix = t * L, poisson_matrix = L;
    heat_matrix.diagonal() += M;
    poisson_matrix.diagonal() += (1e-10 / (mean_mass > 0 ? mean_mass : 1.0)) * M;
    // The two factorisations are independent: one per core.
    detail::ParallelErrors errors;
#pragma omp parallel sections num_threads(2)
    {
#pragma omp section
      errors.run([&] { heat.compute(heat_matrix); });
#pragma omp section
      errors.run([&] { poisson.compute(poisson_matrix); });
    }
    errors.rethrow();
    if (heat.info() != Eigen::Success || poisson.info() != Eigen::Success) {
      throw SolverError(fmt::format("heat method: the {} system could not be factorised",
                                    heat.info() != Eigen::Success ? "heat flow" : "Poisson"));
    }
  }

  /// The positive semi-definite cotangent Laplacian, built column by column in order (each
  /// column: the vertex's neighbours sorted, and its diagonal).
  SparseMatrix cotan_laplacian(const HalfedgeData<double>& cot) const {
    const auto n = Eigen::Index(mesh.n_vertices());
    SparseMatrix L(n, n);
    Eigen::VectorXi sizes(n);
    for (Vertex v : mesh.vertices()) sizes[v.idx()] = int(mesh.valence(v)) + 1;
    L.reserve(sizes);
    std::vector<std::pair<Index, double>> column;
    for (Vertex v : mesh.vertices()) {
      column.clear();
      double diagonal = 0;
      for (Halfedge h : mesh.outgoing_halfedges(v)) {
        const double w = 0.5 * (cot[h] + cot[mesh.opposite(h)]);
        column.emplace_back(mesh.to_vertex(h).idx(), -w);
        diagonal += w;
      }
      column.emplace_back(v.idx(), inert[v.idx()] ? 1.0 : diagonal);
      std::sort(column.begin(), column.end());
      for (std::size_t k = 0; k < column.size(); ++k) {
        // A vertex reached twice (a multi-edge left by a repair) adds up.
        if (k > 0 && column[k].first == column[k - 1].first) {
          L.coeffRef(column[k].first, v.idx()) += column[k].second;
        } else {
          L.insert(column[k].first, v.idx()) = column[k].second;
        }
      }
    }
    L.makeCompressed();
    return L;
  }

  /// Integrated divergence at every vertex of X = -grad u / |grad u| (Crane et al. eq. 4):
  /// each face's share per corner in parallel, then gathered per vertex.
  Eigen::VectorXd divergence_of_normalised_gradient(const Eigen::VectorXd& u) const {
    const std::int64_t n_faces = std::int64_t(faces.size());
    std::vector<std::array<double, 3>> share(faces.size(), {0, 0, 0});
#pragma omp parallel for schedule(static)
    for (std::int64_t f = 0; f < n_faces; ++f) {
      const FaceLayout& face = faces[std::size_t(f)];
      if (face.area == 0) continue;
      Vec2 grad = Vec2::Zero();
      for (int i = 0; i < 3; ++i) {
        const Vec2 e = face.p[(i + 2) % 3] - face.p[(i + 1) % 3];  // edge opposite corner i
        grad += u[face.v[i]] * Vec2(-e.y(), e.x());
      }
      const double norm = grad.norm();
      if (!(norm > 0)) continue;
      const Vec2 X = -grad / norm;
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        const Vec2 e_ij = face.p[j] - face.p[i], e_ik = face.p[k] - face.p[i];
        share[std::size_t(f)][i] = 0.5 * (face.cot[k] * e_ij.dot(X) + face.cot[j] * e_ik.dot(X));
      }
    }
    Eigen::VectorXd div = Eigen::VectorXd::Zero(u.size());
    const std::int64_t n = std::int64_t(mesh.n_vertices());
#pragma omp parallel for schedule(static)
    for (std::int64_t v = 0; v < n; ++v) {
      double sum = 0;
      for (Halfedge h : mesh.outgoing_halfedges(Vertex(Index(v)))) {
        if (!mesh.is_boundary(h)) sum += share[mesh.face(h).idx()][corner_of_halfedge[h]];
      }
      div[v] = sum;
    }
    return div;
  }
};

HeatGeodesicSolver::HeatGeodesicSolver(const SurfaceMesh& mesh, const HeatGeodesicOptions& options)
    : HeatGeodesicSolver(mesh, edge_lengths(mesh), options) {}

HeatGeodesicSolver::HeatGeodesicSolver(const SurfaceMesh& mesh,
                                       const EdgeData<double>& edge_lengths,
                                       const HeatGeodesicOptions& options) {
  check_edge_lengths(mesh, edge_lengths, "heat method");
  if (!(options.time_factor > 0)) {
    throw InvalidInput(
        fmt::format("heat method: time factor must be positive, got {}", options.time_factor));
  }
  impl_ = std::make_unique<Impl>(mesh, edge_lengths, options);
}

HeatGeodesicSolver::~HeatGeodesicSolver() = default;
HeatGeodesicSolver::HeatGeodesicSolver(HeatGeodesicSolver&&) noexcept = default;
HeatGeodesicSolver& HeatGeodesicSolver::operator=(HeatGeodesicSolver&&) noexcept = default;

VertexData<double> HeatGeodesicSolver::distances(std::span<const Vertex> sources) const {
  const Impl& s = *impl_;
  const Index n = Index(s.mesh.n_vertices());
  if (sources.empty()) throw InvalidInput("heat method: no source vertex given");
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  for (Vertex v : sources) {
    if (!v.is_valid() || v.idx() >= n) {
      throw InvalidInput(fmt::format("heat method: source vertex {} out of range", v.idx()));
    }
    delta[v.idx()] = 1;
  }
  const Eigen::VectorXd u = s.heat.solve(delta);
  const Eigen::VectorXd phi = s.poisson.solve(-s.divergence_of_normalised_gradient(u));

  // Shift each component so its sources sit at distance 0 on average.
  const Index n_components = s.components.count;
  std::vector<double> shift(n_components, 0.0);
  std::vector<Index> count(n_components, 0);
  for (Vertex v : sources) {
    const Index c = s.components.vertex_component[v];
    ++count[c];
    shift[c] += phi[v.idx()];
  }
  VertexData<double> result(s.mesh, std::numeric_limits<double>::infinity());
  for (Vertex v : s.mesh.vertices()) {
    const Index c = s.components.vertex_component[v];
    if (count[c] == 0 || s.inert[v.idx()]) continue;
    result[v] = std::max(phi[v.idx()] - shift[c] / count[c], 0.0);
  }
  for (Vertex v : sources) result[v] = 0;
  // Vertices touching only degenerate faces take the distance through their edges.
  for (bool changed = true; changed;) {
    changed = false;
    for (Vertex v : s.mesh.vertices()) {
      if (!s.inert[v.idx()]) continue;
      for (Halfedge h : s.mesh.outgoing_halfedges(v)) {
        const double d = result[s.mesh.to_vertex(h)] + s.lengths[s.mesh.edge(h)];
        if (d < result[v]) {
          result[v] = d;
          changed = true;
        }
      }
    }
  }
  return result;
}

}  // namespace reliefseg
