#include "reliefseg/reuse/relief_base.h"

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
#include "reliefseg/parts/fs_remeshing.h"
#include "reliefseg/relief/texture_period.h"

namespace reliefseg {

namespace {

void check_options(const ReliefBaseOptions& o) {
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!(o.texture_period >= 0) || !(o.cutoff_periods > 0) || !(o.margin_periods >= 0) ||
      !(o.reach_cutoffs > 0) || !(o.fit_edges_per_cutoff > 0) ||
      !(finite(o.texture_period) && finite(o.cutoff_periods) && finite(o.margin_periods) &&
        finite(o.reach_cutoffs) && finite(o.fit_edges_per_cutoff))) {
    throw InvalidInput(fmt::format(
        "relief base: texture period {} (0 to measure it), cutoff {} and margin {} periods, "
        "reach {} cutoffs and {} fit edges a cutoff must be finite, the cutoff, reach and fit "
        "edges positive, the others not negative",
        o.texture_period, o.cutoff_periods, o.margin_periods, o.reach_cutoffs,
        o.fit_edges_per_cutoff));
  }
}

/// The vertices the fit solves for: the relief and the background within `reach` of it (by
/// edge paths), and of those the data, the background beyond `margin`.
struct FitRegion {
  std::vector<Vertex> relief, vertices, data;
  std::vector<char> is_data;  ///< per mesh vertex: 1 for those in `data`
};

FitRegion fit_region(const SurfaceMesh& mesh, std::span<const std::uint8_t> labels, double margin,
                     double reach) {
  FitRegion region{.is_data = std::vector<char>(mesh.n_vertices(), 0)};
  for (Vertex v : mesh.vertices()) {
    if (labels[v.idx()] == 1) region.relief.push_back(v);
  }
  BoundedDijkstra dijkstra(mesh);
  for (const Reached& r : dijkstra.run(region.relief, reach)) {
    if (!mesh.halfedge(r.vertex).is_valid()) continue;
    region.vertices.push_back(r.vertex);
    if (labels[r.vertex.idx()] == 0 && r.distance >= margin) {
      region.data.push_back(r.vertex);
      region.is_data[r.vertex.idx()] = 1;
    }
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
  std::vector<char> state(mesh.n_vertices(), 0);  // 1 in the region, 2 reached
  for (Vertex v : region.vertices) state[v.idx()] = 1;
  std::vector<Vertex> stack;
  for (Vertex seed : region.vertices) {
    if (state[seed.idx()] != 1) continue;
    bool has_data = false;
    stack = {seed};
    state[seed.idx()] = 2;
    while (!stack.empty()) {
      const Vertex v = stack.back();
      stack.pop_back();
      has_data = has_data || region.is_data[v.idx()];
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

/// The fit's unknowns: vertices of the fit mesh and, per region vertex of the scan, where it
/// lies on the fit mesh.
struct FitUnknowns {
  std::vector<Vertex> vertices;  ///< of the fit mesh
  std::vector<Index> index;      ///< per fit-mesh vertex: its unknown, or invalid
  std::vector<SurfacePoint> at;  ///< per region vertex of the scan (FitRegion order)
  std::vector<char> has_data;    ///< per unknown: a data vertex lies on its faces
};

/// The fit mesh's vertices the fit solves for: the corners of each face a region vertex of the
/// scan lies on (its closest point), and each vertex that lies on a face of the scan with a
/// region corner (a fit face may hold no scan vertex at all).
FitUnknowns fit_unknowns(const SurfaceMesh& mesh, const FsMesh& fit_mesh, const FitRegion& region) {
  const SurfaceMesh& coarse = fit_mesh.mesh;
  const ClosestPointQuery query(coarse);
  FitUnknowns u{{},
                std::vector<Index>(coarse.n_vertices(), kInvalidIndex),
                std::vector<SurfacePoint>(region.vertices.size()),
                {}};
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    u.at[i] = query.closest(mesh.position(region.vertices[i])).point;
  }
  const auto take = [&](Vertex c) {
    if (u.index[c.idx()] == kInvalidIndex) {
      u.index[c.idx()] = Index(u.vertices.size());
      u.vertices.push_back(c);
    }
  };
  for (const SurfacePoint& p : u.at) {
    for (Vertex c : coarse.face_vertices(p.face)) take(c);
  }
  std::vector<char> in_region(mesh.n_vertices(), 0);
  for (Vertex v : region.vertices) in_region[v.idx()] = 1;
  for (Vertex c : coarse.vertices()) {
    const auto corners = mesh.face_vertices(fit_mesh.on_input[c].face);
    if (std::any_of(corners.begin(), corners.end(), [&](Vertex v) { return in_region[v.idx()]; })) {
      take(c);
    }
  }
  u.has_data.assign(u.vertices.size(), 0);
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    if (!region.is_data[region.vertices[i].idx()]) continue;
    for (Vertex c : coarse.face_vertices(u.at[i].face)) u.has_data[u.index[c.idx()]] = 1;
  }
  return u;
}

/// The bending term's rows, one at each unknown whose neighbours are all unknowns: the operator
/// per unit area (the umbrella times 4 / e^2, e the fit mesh's mean edge: L ~ (e^2 / 4) grad^2)
/// times the root of the vertex's area on `surface`. A border vertex takes the curve Laplacian
/// along the border (its two border neighbours, as relief/mesh_smoothing.h's umbrella does):
/// over all of them it would pull the border in along the surface where no data hold it; in
/// the cotangent rows at the umbrella's weight relative to the interior (twice the root of its
/// area).
Eigen::SparseMatrix<double> bending_rows(const SurfaceMesh& surface, const FitUnknowns& u,
                                         Bending bending, const VertexData<double>& area,
                                         double edge, std::vector<char>& has_row) {
  has_row.assign(u.vertices.size(), 0);
  const bool cotangent = bending == Bending::Cotangent;
  const double umbrella = 4 / (edge * edge);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(7 * u.vertices.size());
  Eigen::Index rows = 0;
  std::vector<std::pair<Vertex, double>> ring;  // neighbour, weight
  for (Vertex v : u.vertices) {
    ring.clear();
    if (surface.is_boundary(v)) {
      const Halfedge border = surface.halfedge(v);  // a border vertex's: its outgoing border one
      const Vertex a = surface.to_vertex(border), b = surface.from_vertex(surface.prev(border));
      const double la = (surface.position(a) - surface.position(v)).norm(),
                   lb = (surface.position(b) - surface.position(v)).norm();
      if (!cotangent) {
        ring = {{a, 0.5 * umbrella}, {b, 0.5 * umbrella}};
      } else if (la > 0 && lb > 0) {
        ring = {{a, 2 / (la * (la + lb))}, {b, 2 / (lb * (la + lb))}};
      }
    } else {
      for (Halfedge h : surface.outgoing_halfedges(v)) {
        ring.emplace_back(surface.to_vertex(h),
                          cotangent ? 0.5 * cotan_weight(surface, surface.edge(h)) / area[v] : 1);
      }
      if (!cotangent) {
        for (auto& entry : ring) entry.second = umbrella / double(ring.size());
      }
    }
    const bool inside = std::all_of(ring.begin(), ring.end(), [&](const auto& entry) {
      return u.index[entry.first.idx()] != kInvalidIndex;
    });
    if (!inside || ring.empty() || !(area[v] > 0)) continue;
    const double root = std::sqrt(area[v]) * (cotangent && surface.is_boundary(v) ? 2 : 1);
    double sum = 0;
    for (const auto& [a, w] : ring) {
      entries.emplace_back(rows, u.index[a.idx()], root * w);
      sum += w;
    }
    entries.emplace_back(rows, u.index[v.idx()], -root * sum);
    has_row[std::size_t(u.index[v.idx()])] = 1;
    ++rows;
  }
  Eigen::SparseMatrix<double> laplacian(rows, Eigen::Index(u.vertices.size()));
  laplacian.setFromTriplets(entries.begin(), entries.end());
  return laplacian;
}

/// The fit mesh with the unknowns at `solved`.
SurfaceMesh with_unknowns(const SurfaceMesh& coarse, const FitUnknowns& u,
                          const Eigen::MatrixX3d& solved) {
  SurfaceMesh surface = coarse;
  for (std::size_t i = 0; i < u.vertices.size(); ++i) {
    surface.position(u.vertices[i]) = solved.row(Eigen::Index(i)).transpose();
  }
  return surface;
}

/// The thin-plate fit over the unknowns of the fit mesh, whose surface `surface` gives the
/// cotangent weights and areas: minimises
///     sum_data w_v |B(p_v) - x_v|^2 + lambda sum_unknowns a_j (L B)_j^2,
/// B(p_v) the fit mesh's positions interpolated where scan vertex v lies on it, x_v its
/// position, L the operator per unit area, lambda = (cutoff / (2 pi))^4 (both pass half of a
/// wavelength `cutoff`). Umbrella: w_v the mean vertex area of the scan. Cotangent: w_v the
/// area of v's faces projected onto `surface` there: the data are weighed by their area on the
/// base, not on the textured surface, whose steep flanks would pull the mean level towards
/// them (random training seed 5: base RMS 8.1% of h with the scan's own areas, 2.6% with
/// these); and a border unknown without data follows `surface` (the umbrella fit) as data at
/// its area: a thin plate's free border is its least determined part, and on reliefs crossing
/// the mesh's border the cotangent fit alone lifts it there (random training seeds 18, 20).
/// An unknown without a bending row of its own (at the solved region's edge, whose ring leaves
/// it) follows `surface` in the same way: held by data alone, whose barycentric weights may be
/// small, such vertices flew off by up to 137 mm (random training seed 24 at 20k: base max
/// error 153% of h, 20% with them held).
/// \throw InvalidInput if the system cannot be factorised.
Eigen::MatrixX3d thin_plate_fit(const SurfaceMesh& mesh, const SurfaceMesh& surface,
                                const FitRegion& region, const FitUnknowns& u, double cutoff,
                                Bending bending) {
  const bool cotangent = bending == Bending::Cotangent;
  const VertexData<double> area = vertex_areas(surface);
  std::vector<char> has_row;
  const Eigen::SparseMatrix<double> laplacian =
      bending_rows(surface, u, bending, area, mean_edge_length(surface), has_row);
  const double lambda = std::pow(cutoff / (2 * std::numbers::pi), 4);
  const auto n = Eigen::Index(u.vertices.size());
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(n, 3);
  std::vector<Eigen::Triplet<double>> entries;
  const double mean_area = surface_area(mesh) / double(mesh.n_vertices());
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    const Vertex v = region.vertices[i];
    if (!region.is_data[v.idx()]) continue;
    const SurfacePoint& p = u.at[i];
    double w = mean_area;
    if (cotangent) {
      const Vec3 normal = face_normal(surface, p.face);
      w = 0;
      for (Face f : mesh.incident_faces(v)) {
        w += face_area(mesh, f) / 3 * std::abs(face_normal(mesh, f).dot(normal));
      }
    }
    const auto corners = surface.face_vertices(p.face);
    for (int a = 0; a < 3; ++a) {
      const Index ia = u.index[corners[a].idx()];
      rhs.row(ia) += w * p.bary[a] * mesh.position(v).transpose();
      for (int b = 0; b < 3; ++b) {
        entries.emplace_back(ia, u.index[corners[b].idx()], w * p.bary[a] * p.bary[b]);
      }
    }
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const Vertex c = u.vertices[std::size_t(j)];
    if (has_row[std::size_t(j)] &&
        !(cotangent && !u.has_data[std::size_t(j)] && surface.is_boundary(c))) {
      continue;
    }
    entries.emplace_back(j, j, area[c]);
    rhs.row(j) += area[c] * surface.position(c).transpose();
  }
  Eigen::SparseMatrix<double> system(n, n);
  system.setFromTriplets(entries.begin(), entries.end());
  system += lambda * Eigen::SparseMatrix<double>(laplacian.transpose() * laplacian);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> cholesky(system);
  if (cholesky.info() != Eigen::Success) {
    throw InvalidInput("relief base: the fit's system could not be factorised");
  }
  return cholesky.solve(rhs);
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

  // The fit mesh: the scan remeshed isotropically at edge cutoff / fit_edges_per_cutoff (but
  // no finer than the scan), the relief included; its vertices lie on the scan.
  const double edge = out.cutoff / options.fit_edges_per_cutoff;
  const double faces =
      std::min(surface_area(mesh) / (std::sqrt(3.0) / 4 * edge * edge), double(mesh.n_faces()));
  const FsRemeshing remeshed =
      fs_remesh(mesh, {.target_faces = std::max(kMinTargetFaces, std::size_t(std::llround(faces))),
                       .embedding = {.sensitivity = 0}});
  const SurfaceMesh& coarse = remeshed.mesh.mesh;
  const FitUnknowns u = fit_unknowns(mesh, remeshed.mesh, region);
  out.fit_vertices = u.vertices.size();
  // Two fits: the umbrella's, whose uniform weights do not see the relief's walls under the
  // fill but bend it where the mesh's density changes (the fit mesh is uniform in space, so
  // denser than the base under steep walls); then the cotangent one on the first fit's
  // surface, which has the base's metric and no dependence on the density.
  const SurfaceMesh first = with_unknowns(
      coarse, u, thin_plate_fit(mesh, coarse, region, u, out.cutoff, Bending::Umbrella));
  const SurfaceMesh fitted = with_unknowns(
      coarse, u, thin_plate_fit(mesh, first, region, u, out.cutoff, Bending::Cotangent));
  // Each vertex's base is its closest point on the fitted surface: a relief that is a height
  // field over its base projects onto it without folds, so the base under the relief (and its
  // flattening) keeps the relief's layout.
  out.base = VertexData<Vec3>(mesh);
  for (Vertex v : mesh.vertices()) out.base[v] = mesh.position(v);
  out.height = VertexData<double>(mesh, 0.0);
  const ClosestPointQuery on_fit(fitted);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    const Vertex v = region.vertices[i];
    const ClosestPoint c = on_fit.closest(mesh.position(v), u.at[i].face);
    out.base[v] = c.position;
    const Vec3 normal = face_normal(fitted, c.point.face);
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
