#include "reliefseg/relief/relief_base.h"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "detail/timing.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/relief/texture_period.h"

namespace reliefseg {

namespace {

void check_options(const ReliefBaseOptions& o) {
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!(o.texture_period >= 0) || !(o.cutoff_periods > 0) || !(o.margin_periods >= 0) ||
      !(o.reach_cutoffs > 0) ||
      !(finite(o.texture_period) && finite(o.cutoff_periods) && finite(o.margin_periods) &&
        finite(o.reach_cutoffs))) {
    throw InvalidInput(fmt::format(
        "relief base: texture period {} (0 to measure it), cutoff {} and margin {} periods and "
        "reach {} cutoffs must be finite, the cutoff and reach positive, the others not negative",
        o.texture_period, o.cutoff_periods, o.margin_periods, o.reach_cutoffs));
  }
}

/// The vertices the fit solves for: the relief and the background within `reach` of it (by
/// edge paths), and of those the data, the background beyond `margin`.
struct FitRegion {
  std::vector<Vertex> relief, vertices, data;
};

FitRegion fit_region(const SurfaceMesh& mesh, std::span<const std::uint8_t> labels, double margin,
                     double reach) {
  FitRegion region;
  for (Vertex v : mesh.vertices()) {
    if (labels[v.idx()] == 1) region.relief.push_back(v);
  }
  BoundedDijkstra dijkstra(mesh);
  for (const Reached& r : dijkstra.run(region.relief, reach)) {
    if (!mesh.halfedge(r.vertex).is_valid()) continue;
    region.vertices.push_back(r.vertex);
    if (labels[r.vertex.idx()] == 0 && r.distance >= margin) region.data.push_back(r.vertex);
  }
  return region;
}

/// Background spots for measuring the texture's period: kDiscs discs spread over the background
/// (farthest points among a sample of its vertices), each of geodesic radius 0.15 times that of
/// a disc of the background's area, a size in model units whatever the resolution.
std::vector<Vertex> background_discs(const SurfaceMesh& mesh,
                                     std::span<const std::uint8_t> labels) {
  constexpr std::size_t kDiscs = 6, kCandidates = 2000;
  double area = 0;
  std::vector<Vertex> background;
  for (Face f : mesh.faces()) {
    const auto corners = mesh.face_vertices(f);
    if (std::none_of(corners.begin(), corners.end(),
                     [&](Vertex v) { return labels[v.idx()] == 1; })) {
      area += face_area(mesh, f);
    }
  }
  for (Vertex v : mesh.vertices()) {
    if (labels[v.idx()] == 0 && mesh.halfedge(v).is_valid()) background.push_back(v);
  }
  if (background.empty()) return {};
  std::vector<Vertex> candidates;
  const std::size_t stride = std::max<std::size_t>(1, background.size() / kCandidates);
  for (std::size_t i = 0; i < background.size(); i += stride) candidates.push_back(background[i]);
  std::vector<Vertex> centres{candidates[candidates.size() / 2]};
  std::vector<double> nearest(candidates.size(), std::numeric_limits<double>::infinity());
  while (centres.size() < std::min(kDiscs, candidates.size())) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      nearest[i] = std::min(nearest[i],
                            (mesh.position(candidates[i]) - mesh.position(centres.back())).norm());
      if (nearest[i] > nearest[best]) best = i;
    }
    centres.push_back(candidates[best]);
  }
  const double radius = 0.15 * std::sqrt(area / std::numbers::pi);
  BoundedDijkstra dijkstra(mesh);
  std::vector<char> taken(mesh.n_vertices(), 0);
  std::vector<Vertex> spots;
  for (Vertex c : centres) {
    for (const Reached& r : dijkstra.run(std::span(&c, 1), radius)) {
      if (labels[r.vertex.idx()] == 0 && !taken[r.vertex.idx()]) {
        taken[r.vertex.idx()] = 1;
        spots.push_back(r.vertex);
      }
    }
  }
  return spots;
}

/// Refuses a connected piece of the region with no data: nothing would hold its base in place
/// (its system would be singular).
void check_pieces(const SurfaceMesh& mesh, const FitRegion& region) {
  std::vector<char> state(mesh.n_vertices(), 0);  // 1 in the region, 2 reached, 3 data
  for (Vertex v : region.vertices) state[v.idx()] = 1;
  std::vector<char> is_data(mesh.n_vertices(), 0);
  for (Vertex v : region.data) is_data[v.idx()] = 1;
  std::vector<Vertex> stack;
  for (Vertex seed : region.vertices) {
    if (state[seed.idx()] != 1) continue;
    bool has_data = false;
    stack = {seed};
    state[seed.idx()] = 2;
    while (!stack.empty()) {
      const Vertex v = stack.back();
      stack.pop_back();
      has_data = has_data || is_data[v.idx()];
      for (Vertex a : mesh.one_ring(v)) {
        if (state[a.idx()] == 1) state[a.idx()] = 2, stack.push_back(a);
      }
    }
    if (!has_data) {
      throw InvalidInput(fmt::format(
          "relief base: the relief near vertex {} has no background beyond the margin within "
          "reach, so nothing places the base under it",
          seed.idx()));
    }
  }
}

/// A sparse Cholesky factorisation and the structure of the system it was ordered for: a system
/// of the same structure skips the ordering.
struct FitSolver {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> cholesky;
  std::vector<int> outer, inner;

  /// \throw InvalidInput if the system cannot be factorised.
  Eigen::MatrixX3d solve(Eigen::SparseMatrix<double>& system, const Eigen::MatrixX3d& rhs) {
    system.makeCompressed();
    const int* o = system.outerIndexPtr();
    const int* i = system.innerIndexPtr();
    if (outer.size() != std::size_t(system.outerSize() + 1) ||
        !std::equal(outer.begin(), outer.end(), o) ||
        inner.size() != std::size_t(system.nonZeros()) ||
        !std::equal(inner.begin(), inner.end(), i)) {
      cholesky.analyzePattern(system);
      outer.assign(o, o + system.outerSize() + 1);
      inner.assign(i, i + system.nonZeros());
    }
    cholesky.factorize(system);
    if (cholesky.info() != Eigen::Success) {
      throw InvalidInput("relief base: the fit's system could not be factorised");
    }
    return cholesky.solve(rhs);
  }
};

/// The operator the fit's bending term applies.
enum class Bending {
  Umbrella,   ///< uniform weights: combinatorial, so blind to the relief's shape under the fit
  Cotangent,  ///< the Laplace-Beltrami operator of a given surface: blind to the mesh's density
};

/// cot a + cot b of the angles opposite edge e in its faces of `surface`; a degenerate corner
/// counts 0.
double cotan_weight(const SurfaceMesh& surface, Edge e) {
  double sum = 0;
  for (int side = 0; side < 2; ++side) {
    const Halfedge h = surface.halfedge(e, side);
    if (surface.is_boundary(h)) continue;
    const Vec3& o = surface.position(surface.to_vertex(surface.next(h)));
    const Vec3 a = surface.position(surface.from_vertex(h)) - o,
               b = surface.position(surface.to_vertex(h)) - o;
    const double sine = a.cross(b).norm();
    if (sine > 0) sum += a.dot(b) / sine;
  }
  return sum;
}

/// The bending term's rows, one at each region vertex whose neighbours all lie in the region:
/// the umbrella (the vertex minus its neighbours' mean) or the cotangent Laplacian per unit
/// area times the root of the vertex's `area`. A border vertex takes the curve Laplacian along
/// the border (its two border neighbours, as relief/mesh_smoothing.h's umbrella does): over all
/// of them it would pull the border in along the surface where no data hold it; in the
/// cotangent rows at the umbrella's weight relative to the interior (twice the root of its
/// area).
Eigen::SparseMatrix<double> bending_rows(const SurfaceMesh& surface, const FitRegion& region,
                                         std::span<const Index> unknown, Bending bending,
                                         const VertexData<double>& area) {
  const bool cotangent = bending == Bending::Cotangent;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(7 * region.vertices.size());
  Eigen::Index rows = 0;
  std::vector<std::pair<Vertex, double>> ring;  // neighbour, weight
  for (Vertex v : region.vertices) {
    ring.clear();
    if (surface.is_boundary(v)) {
      const Halfedge border = surface.halfedge(v);  // a border vertex's: its outgoing border one
      const Vertex a = surface.to_vertex(border), b = surface.from_vertex(surface.prev(border));
      const double la = (surface.position(a) - surface.position(v)).norm(),
                   lb = (surface.position(b) - surface.position(v)).norm();
      if (!cotangent) {
        ring = {{a, 0.5}, {b, 0.5}};
      } else if (la > 0 && lb > 0) {
        ring = {{a, 2 / (la * (la + lb))}, {b, 2 / (lb * (la + lb))}};
      }
    } else {
      for (Halfedge h : surface.outgoing_halfedges(v)) {
        ring.emplace_back(surface.to_vertex(h),
                          cotangent ? 0.5 * cotan_weight(surface, surface.edge(h)) / area[v] : 1);
      }
      if (!cotangent) {
        for (auto& entry : ring) entry.second = 1.0 / double(ring.size());
      }
    }
    const bool inside = std::all_of(ring.begin(), ring.end(), [&](const auto& entry) {
      return unknown[entry.first.idx()] != kInvalidIndex;
    });
    if (!inside || ring.empty() || !(area[v] > 0)) continue;
    const double root = std::sqrt(area[v]) * (cotangent && surface.is_boundary(v) ? 2 : 1);
    double sum = 0;
    for (const auto& [a, w] : ring) {
      entries.emplace_back(rows, unknown[a.idx()], root * w);
      sum += w;
    }
    entries.emplace_back(rows, unknown[v.idx()], -root * sum);
    ++rows;
  }
  Eigen::SparseMatrix<double> laplacian(rows, Eigen::Index(region.vertices.size()));
  laplacian.setFromTriplets(entries.begin(), entries.end());
  return laplacian;
}

/// The thin-plate fit over the region: minimises sum_data w_v |B_v - x_v|^2 + lambda |L B|^2
/// with L of `bending` on `surface` (the mesh's connectivity; its positions give the cotangent
/// weights and areas), the data x_v the mesh's own positions. Umbrella: w_v = 1,
/// lambda = (cutoff / (pi e))^4 (L ~ (e^2 / 4) grad^2 on a mesh of mean edge e). Cotangent: w_v
/// the vertex's area, |L B|^2 the integral of |Laplacian B|^2, lambda = (cutoff / (2 pi))^4.
/// Both pass half of a wavelength `cutoff`. In the cotangent fit a border vertex without data
/// follows `surface` (the umbrella fit) as data: a thin plate's free border is its least
/// determined part, and on reliefs crossing the mesh's border the cotangent fit alone lifts it
/// there (random training seeds 18, 20: base RMS 7.2 -> 11.5% and 2.6 -> 3.4% of h; with the
/// border following and its rows' weight, 9.4% and 2.6%).
Eigen::MatrixX3d thin_plate_fit(const SurfaceMesh& mesh, const SurfaceMesh& surface,
                                const FitRegion& region, std::span<const Index> unknown,
                                double cutoff, Bending bending, FitSolver& solver) {
  const bool cotangent = bending == Bending::Cotangent;
  const VertexData<double> area = cotangent ? vertex_areas(surface) : VertexData<double>(mesh, 1.0);
  const Eigen::SparseMatrix<double> laplacian =
      bending_rows(surface, region, unknown, bending, area);
  const double lambda = std::pow(cotangent ? cutoff / (2 * std::numbers::pi)
                                           : cutoff / (std::numbers::pi * mean_edge_length(mesh)),
                                 4);
  Eigen::SparseMatrix<double> system =
      lambda * Eigen::SparseMatrix<double>(laplacian.transpose() * laplacian);
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(Eigen::Index(region.vertices.size()), 3);
  std::vector<char> is_data(mesh.n_vertices(), 0);
  const auto follow = [&](Vertex v, const Vec3& x) {
    system.coeffRef(unknown[v.idx()], unknown[v.idx()]) += area[v];
    rhs.row(unknown[v.idx()]) = area[v] * x.transpose();
  };
  for (Vertex v : region.data) is_data[v.idx()] = 1, follow(v, mesh.position(v));
  for (Vertex v : region.vertices) {
    if (cotangent && !is_data[v.idx()] && surface.is_boundary(v)) follow(v, surface.position(v));
  }
  return solver.solve(system, rhs);
}

}  // namespace

ReliefBase estimate_relief_base(const SurfaceMesh& mesh, std::span<const std::uint8_t> labels,
                                const ReliefBaseOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  if (labels.size() != mesh.n_vertices()) {
    throw InvalidInput(fmt::format("relief base: {} labels for a mesh of {} vertices",
                                   labels.size(), mesh.n_vertices()));
  }
  if (std::find(labels.begin(), labels.end(), 1) == labels.end()) {
    throw InvalidInput("relief base: no vertex is labelled relief");
  }
  ReliefBase out;
  out.texture_period = options.texture_period;
  if (out.texture_period == 0) {
    const TexturePeriod measured = estimate_texture_period(mesh, background_discs(mesh, labels));
    out.texture_period = measured.period;
    // The structure function's maximum needs pairs of vertices well beyond its lag: a lag over
    // a third of the discs' diameter rests on their few farthest pairs (on the catalogue at
    // 8k-60k vertices every reading with a lag over 0.42 of it was 2-4 times the true period,
    // every right one under 0.25).
    if (measured.period > 0 && measured.lag > measured.spot_diameter / 3) {
      out.problems.push_back(fmt::format(
          "relief base: the texture period read on the background, {:.3g}, is uncertain: its lag "
          "is over a third of the {:.3g} across the discs it was measured on (too few pairs of "
          "vertices reach it; a texture under about 4 edges a period, or none); give the period "
          "(--texture-period)",
          measured.period, measured.spot_diameter));
    }
    out.period_measured = true;
    if (!(out.texture_period > 0)) {
      throw InvalidInput(
          "relief base: the background shows no texture period to measure; give one "
          "(--texture-period)");
    }
  }
  out.cutoff = options.cutoff_periods * out.texture_period;
  const FitRegion region = fit_region(mesh, labels, options.margin_periods * out.texture_period,
                                      options.reach_cutoffs * out.cutoff);
  if (region.data.empty()) {
    throw InvalidInput("relief base: no background vertex lies beyond the margin of the relief");
  }
  check_pieces(mesh, region);
  out.data_vertices = region.data.size();

  std::vector<Index> unknown(mesh.n_vertices(), kInvalidIndex);
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    unknown[region.vertices[i].idx()] = Index(i);
  }
  // Two fits: the umbrella's, whose uniform weights do not see the relief's walls under the
  // fill but bend it where the mesh's density changes (by 0.3 mm under a relief placed on a
  // cylinder of radius 40 with coarser faces around it); then the cotangent one on the first
  // fit's surface, which has the base's metric and no dependence on the density.
  FitSolver solver;
  const Eigen::MatrixX3d first =
      thin_plate_fit(mesh, mesh, region, unknown, out.cutoff, Bending::Umbrella, solver);
  SurfaceMesh surface = mesh;
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    surface.position(region.vertices[i]) = first.row(Eigen::Index(i)).transpose();
  }
  const Eigen::MatrixX3d fitted =
      thin_plate_fit(mesh, surface, region, unknown, out.cutoff, Bending::Cotangent, solver);
  out.base = VertexData<Vec3>(mesh);
  for (Vertex v : mesh.vertices()) {
    const Index i = unknown[v.idx()];
    out.base[v] = i == kInvalidIndex ? mesh.position(v) : Vec3(fitted.row(i).transpose());
  }

  SurfaceMesh base_mesh = mesh;
  for (Vertex v : mesh.vertices()) base_mesh.position(v) = out.base[v];
  const ClosestPointQuery query(base_mesh);
  out.height = VertexData<double>(mesh, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    const Vertex v = region.vertices[i];
    const Halfedge h = mesh.halfedge(v);
    const Face hint = mesh.face(h).is_valid() ? mesh.face(h) : mesh.face(mesh.opposite(h));
    const ClosestPoint c = query.closest(mesh.position(v), hint);
    const Vec3 normal = face_normal(base_mesh, c.point.face);
    out.height[v] = (mesh.position(v) - c.position).dot(normal) >= 0 ? c.distance : -c.distance;
  }
  double squares = 0;
  for (Vertex v : region.data) squares += out.height[v] * out.height[v];
  out.background_rms = std::sqrt(squares / double(region.data.size()));
  out.seconds = detail::seconds_since(start);
  return out;
}

BuiltMesh relief_faces(const SurfaceMesh& mesh, std::span<const std::uint8_t> labels) {
  if (labels.size() != mesh.n_vertices()) {
    throw InvalidInput(fmt::format("relief faces: {} labels for a mesh of {} vertices",
                                   labels.size(), mesh.n_vertices()));
  }
  PolygonSoup soup;
  std::vector<Index> piece_of(mesh.n_vertices(), kInvalidIndex);
  std::vector<Index> vertex_of;
  for (Face f : mesh.faces()) {
    const auto corners = mesh.face_vertices(f);
    if (!std::all_of(corners.begin(), corners.end(),
                     [&](Vertex v) { return labels[v.idx()] == 1; })) {
      continue;
    }
    for (Vertex v : corners) {
      if (piece_of[v.idx()] == kInvalidIndex) {
        piece_of[v.idx()] = Index(vertex_of.size());
        vertex_of.push_back(v.idx());
        soup.points.push_back(mesh.position(v));
      }
      soup.indices.push_back(piece_of[v.idx()]);
    }
    soup.face_offsets.push_back(soup.indices.size());
  }
  if (soup.n_faces() == 0) throw InvalidInput("relief faces: no face has three relief corners");
  BuiltMesh out = build_mesh(std::move(soup), {.source = "the relief"});
  // Through the builder's map (it may split a vertex the faces meet at only) to mesh vertices.
  for (Index& v : out.input_vertex) v = vertex_of[v];
  return out;
}

BaseUnder base_under(const SurfaceMesh& relief, const ClosestPointQuery& mesh,
                     const ReliefBase& base) {
  if (base.base.size() != mesh.mesh().n_vertices() ||
      base.height.size() != mesh.mesh().n_vertices()) {
    throw InvalidInput("base under: the base was not fitted on this mesh");
  }
  BaseUnder out{relief, std::vector<double>(relief.n_vertices())};
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < Index(relief.n_vertices()); ++i) {
    const SurfacePoint p = mesh.closest(relief.position(Vertex(i))).point;
    out.base.position(Vertex(i)) = interpolate(mesh.mesh(), base.base, p);
    out.height[i] = interpolate(mesh.mesh(), base.height, p);
  }
  return out;
}

}  // namespace reliefseg
