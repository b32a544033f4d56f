#include "reliefseg/core/mesh_builder.h"

#include <fmt/format.h>
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "detail/huge_pages.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace detail {

/// Fills a SurfaceMesh's arrays; the only code that touches them directly.
struct MeshAssembler {
  /// `scratch`: any array, whose memory holds the halfedge ids of the corners (fresh memory
  /// costs its page faults: 240 MB at 10M vertices).
  static SurfaceMesh assemble(VertexData<Vec3> positions, const std::vector<Index>& corner_vertex,
                              const std::vector<Index>& glued, std::vector<Index> scratch);
};

}  // namespace detail

namespace {

std::string prefix(const BuildOptions& options) {
  return options.source.empty() ? std::string() : options.source + ": ";
}

void check_points(const PolygonSoup& soup, const BuildOptions& options) {
  const std::int64_t n = std::int64_t(soup.points.size());
  std::int64_t bad = 0, first = n, huge = 0, first_huge = n;
#pragma omp parallel for reduction(+ : bad, huge) reduction(min : first, first_huge)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3& p = soup.points[std::size_t(i)];
    if (!p.allFinite()) {
      ++bad;
      first = std::min(first, i);
    } else if (p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      ++huge;
      first_huge = std::min(first_huge, i);
    }
  }
  const auto vertices = [](std::int64_t count) {
    return count == 1 ? "vertex has" : "vertices have";
  };
  if (bad > 0) {
    throw InvalidInput(fmt::format("{}{} {} NaN or infinite coordinates (first: vertex {})",
                                   prefix(options), bad, vertices(bad), first));
  }
  if (huge > 0) {
    throw InvalidInput(fmt::format(
        "{}{} {} coordinates beyond {:g} in magnitude, whose squares overflow (first: vertex {})",
        prefix(options), huge, vertices(huge), kMaxCoordinate, first_huge));
  }
}

void check_face(std::span<const Index> face, std::size_t f, std::size_t n_points,
                const BuildOptions& options, std::vector<Index>& scratch) {
  if (face.size() < 3) {
    throw InvalidInput(fmt::format("{}face {} has {} vertices; at least 3 needed", prefix(options),
                                   f, face.size()));
  }
  for (Index v : face) {
    if (v >= n_points) {
      throw InvalidInput(fmt::format("{}face {} refers to vertex {} but there are {} vertices",
                                     prefix(options), f, v, n_points));
    }
  }
  Index repeated = kInvalidIndex;
  if (face.size() == 3) {
    if (face[0] == face[1] || face[0] == face[2]) repeated = face[0];
    if (face[1] == face[2]) repeated = face[1];
  } else {
    scratch.assign(face.begin(), face.end());
    std::sort(scratch.begin(), scratch.end());
    const auto it = std::adjacent_find(scratch.begin(), scratch.end());
    if (it != scratch.end()) repeated = *it;
  }
  if (repeated != kInvalidIndex) {
    throw InvalidInput(fmt::format("{}face {} repeats vertex {}", prefix(options), f, repeated));
  }
}

/// Fan triangulation into corners: corner 3t+i is vertex i of triangle t. Fills the map from
/// triangles to input faces. A soup of triangles only gives its own index array (moved, not
/// copied: 240 MB at 10M vertices).
std::vector<Index> triangulate(PolygonSoup& soup, const BuildOptions& options,
                               std::vector<Index>& input_face, MeshReport& report) {
  const std::size_t n_faces = soup.n_faces();
  std::size_t n_triangles = 0;
  bool triangles = true;
  for (std::size_t f = 0; f < n_faces; ++f) {
    const std::size_t size = soup.face_offsets[f + 1] - soup.face_offsets[f];
    n_triangles += size > 2 ? size - 2 : 0;
    triangles = triangles && size == 3;
  }
  std::vector<Index> corners, scratch;
  detail::assign_huge(input_face, n_triangles, Index(0));
  if (!triangles) detail::assign_huge(corners, 3 * n_triangles, Index(0));
  std::size_t t = 0;
  for (std::size_t f = 0; f < n_faces; ++f) {
    const auto face = soup.face(f);
    check_face(face, f, soup.points.size(), options, scratch);
    if (face.size() > 3) ++report.triangulated_polygons;
    for (std::size_t k = 1; k + 1 < face.size(); ++k, ++t) {
      if (!triangles) {
        corners[3 * t] = face[0];
        corners[3 * t + 1] = face[k];
        corners[3 * t + 2] = face[k + 1];
      }
      input_face[t] = Index(f);
    }
  }
  if (triangles) corners = std::move(soup.indices);
  soup.indices = {};
  soup.face_offsets = {};
  return corners;
}

void count_degenerate(const std::vector<Vec3>& points, const std::vector<Index>& corners,
                      MeshReport& report) {
  const std::int64_t n = std::int64_t(corners.size() / 3);
  std::int64_t count = 0, first = n;
#pragma omp parallel for reduction(+ : count) reduction(min : first)
  for (std::int64_t t = 0; t < n; ++t) {
    const Vec3& a = points[corners[3 * t]];
    const Vec3& b = points[corners[3 * t + 1]];
    const Vec3& c = points[corners[3 * t + 2]];
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    // Twice the area over the squared longest edge is the height relative to that edge.
    if (longest == 0 || (b - a).cross(c - a).norm() < 1e-10 * longest) {
      ++count;
      first = std::min(first, t);
    }
  }
  report.degenerate_faces = std::size_t(count);
  if (count > 0) report.first_degenerate_face = Index(first);
}

Index next_corner(Index c) {
  return c - c % 3 + (c + 1) % 3;
}
Index prev_corner(Index c) {
  return c - c % 3 + (c + 2) % 3;
}

/// Corner halfedges grouped by origin vertex (compressed rows): corner 3t+i is also the
/// halfedge of triangle t from its vertex i to vertex i+1. A row is in corner order, or, for a
/// vertex of more than kScanned corners, sorted by the halfedge's target vertex (then corner),
/// so that the corners of one edge are a binary search away, not a scan of the fan (which made
/// a vertex of degree d cost d^2: a 131k-triangle fan took 17 s).
struct CornersByVertex {
  static constexpr Index kScanned = 16;
  std::vector<Index> offsets;
  std::vector<Index> corners;

  CornersByVertex(std::size_t n_vertices, const std::vector<Index>& corner_vertex) {
    detail::assign_huge(offsets, n_vertices + 1, Index(0));
    detail::assign_huge(corners, corner_vertex.size(), Index(0));
    for (Index v : corner_vertex) ++offsets[v + 1];
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index c = 0; c < corner_vertex.size(); ++c) corners[fill[corner_vertex[c]]++] = c;
    for (Index v = 0; v < Index(n_vertices); ++v) {
      if (offsets[v + 1] - offsets[v] <= kScanned) continue;
      std::sort(corners.begin() + offsets[v], corners.begin() + offsets[v + 1],
                [&](Index c, Index d) {
                  const Index a = corner_vertex[next_corner(c)], b = corner_vertex[next_corner(d)];
                  return a != b ? a < b : c < d;
                });
    }
  }
  std::span<const Index> of(Index v) const {
    return {corners.data() + offsets[v], corners.data() + offsets[v + 1]};
  }
  /// How many corners run from `a` to `b`, and the lowest of them (kInvalidIndex if none).
  std::pair<Index, Index> from_to(Index a, Index b, const std::vector<Index>& corner_vertex) const {
    const auto target = [&](Index c) { return corner_vertex[next_corner(c)]; };
    const std::span<const Index> row = of(a);
    if (row.size() <= kScanned) {
      Index count = 0, first = kInvalidIndex;
      for (Index c : row) {
        if (target(c) == b && count++ == 0) first = c;
      }
      return {count, first};
    }
    const auto begin =
        std::partition_point(row.begin(), row.end(), [&](Index c) { return target(c) < b; });
    const auto end =
        std::partition_point(begin, row.end(), [&](Index c) { return target(c) == b; });
    return {Index(end - begin), begin == end ? kInvalidIndex : *begin};
  }
};

/// The corners running a->b and b->a for the edge of corner c.
struct EdgeUse {
  Index same = 0, first_same = kInvalidIndex, reverse = 0, first_reverse = kInvalidIndex;

  EdgeUse(Index c, const std::vector<Index>& corner_vertex, const CornersByVertex& out) {
    const Index a = corner_vertex[c], b = corner_vertex[next_corner(c)];
    std::tie(same, first_same) = out.from_to(a, b, corner_vertex);
    std::tie(reverse, first_reverse) = out.from_to(b, a, corner_vertex);
  }
  bool is_manifold() const { return same <= 1 && reverse <= 1; }
};

/// Decides which pairs of opposite corner halfedges become one edge: the manifold pairs, and
/// on a non-manifold edge the first a->b with the first b->a; every other one is a boundary.
std::vector<Index> glue_edges(const std::vector<Index>& corner_vertex, const CornersByVertex& out,
                              const BuildOptions& options, MeshReport& report) {
  const std::int64_t n = std::int64_t(corner_vertex.size());
  std::vector<Index> glued;
  detail::assign_huge(glued, std::size_t(n), kInvalidIndex);
  std::int64_t crowded = 0, inconsistent = 0, first_bad = n;
#pragma omp parallel for reduction(+ : crowded, inconsistent) reduction(min : first_bad)
  for (std::int64_t i = 0; i < n; ++i) {
    const Index c = Index(i);
    const EdgeUse use(c, corner_vertex, out);
    if (use.first_same == c && use.reverse > 0) glued[c] = use.first_reverse;
    // Count each offending undirected edge once, at its lowest corner.
    if (use.is_manifold() || std::min(use.first_same, use.first_reverse) != c) continue;
    use.same + use.reverse > 2 ? ++crowded : ++inconsistent;
    first_bad = std::min(first_bad, i);
  }
  report.non_manifold_edges = std::size_t(crowded);
  report.inconsistent_edges = std::size_t(inconsistent);
  if (first_bad < n && options.non_manifold == NonManifoldPolicy::Refuse) {
    const Index c = Index(first_bad);
    const EdgeUse use(c, corner_vertex, out);
    throw InvalidInput(fmt::format(
        "{}{} edge between vertices {} and {} ({} faces); refused (the split policy for "
        "non-manifold input repairs it)",
        prefix(options), use.same + use.reverse > 2 ? "non-manifold" : "inconsistently oriented",
        corner_vertex[c], corner_vertex[next_corner(c)], use.same + use.reverse));
  }
  return glued;
}

/// The corners of the fan around their vertex that contains corner `start`, found by crossing
/// glued edges both ways; marks them visited.
void walk_fan(Index start, const std::vector<Index>& glued, std::vector<char>& visited,
              std::vector<Index>& fan) {
  fan.clear();
  Index c = start;
  while (true) {  // across the outgoing edge of each corner
    visited[c] = 1;
    fan.push_back(c);
    const Index g = glued[c];
    if (g == kInvalidIndex) break;
    c = next_corner(g);
    if (c == start) return;  // a closed fan: an interior vertex
  }
  for (c = start;;) {  // across the incoming edge
    const Index g = glued[prev_corner(c)];
    if (g == kInvalidIndex) return;
    c = g;
    visited[c] = 1;
    fan.push_back(c);
  }
}

/// Gives every fan after a vertex's first its own copy of the vertex (in place on the corners)
/// and extends the positions and the input-vertex map.
void split_fans(std::vector<Index>& corner_vertex, const CornersByVertex& out,
                const std::vector<Index>& glued, const BuildOptions& options,
                VertexData<Vec3>& positions, std::vector<Index>& input_vertex, MeshReport& report) {
  std::vector<char> visited;
  detail::assign_huge(visited, corner_vertex.size(), char(0));
  std::vector<Index> fan;
  const Index n_vertices = Index(positions.size());
  for (Index v = 0; v < n_vertices; ++v) {
    const auto corners = out.of(v);
    if (corners.empty()) ++report.isolated_vertices;
    int fans = 0;
    for (Index c : corners) {
      if (visited[c]) continue;
      walk_fan(c, glued, visited, fan);
      if (fans++ == 0) continue;  // the first fan keeps the vertex
      if (options.non_manifold == NonManifoldPolicy::Refuse) {
        throw InvalidInput(fmt::format(
            "{}non-manifold vertex {} (its faces form several fans); refused (the split policy "
            "for non-manifold input repairs it)",
            prefix(options), v));
      }
      const Index copy = Index(positions.size());
      positions.raw().push_back(positions.raw()[v]);
      input_vertex.push_back(v);
      ++report.added_vertices;
      for (Index d : fan) corner_vertex[d] = copy;
    }
    if (fans > 1) ++report.non_manifold_vertices;
  }
}

}  // namespace

SurfaceMesh detail::MeshAssembler::assemble(VertexData<Vec3> positions,
                                            const std::vector<Index>& corner_vertex,
                                            const std::vector<Index>& glued,
                                            std::vector<Index> scratch) {
  const Index n_corners = Index(corner_vertex.size());
  SurfaceMesh mesh;
  // Halfedge ids: every corner gets one; a glued pair shares an edge, an unglued corner's edge
  // gets a boundary twin.
  std::vector<Index> hid = std::move(scratch);
  detail::assign_huge(hid, n_corners, kInvalidIndex);
  Index n_halfedges = 0;
  for (Index c = 0; c < n_corners; ++c) {
    if (glued[c] == kInvalidIndex) {
      hid[c] = n_halfedges;
      n_halfedges += 2;
    } else if (c < glued[c]) {
      hid[c] = n_halfedges;
      hid[glued[c]] = n_halfedges + 1;
      n_halfedges += 2;
    }
  }
  detail::assign_huge(mesh.to_vertex_, n_halfedges, Vertex());
  detail::assign_huge(mesh.next_, n_halfedges, Halfedge());
  detail::assign_huge(mesh.prev_, n_halfedges, Halfedge());
  detail::assign_huge(mesh.face_, n_halfedges, Face());
  detail::assign_huge(mesh.vertex_halfedge_, positions.size(), Halfedge());
  detail::assign_huge(mesh.face_halfedge_, n_corners / 3, Halfedge());
  std::vector<Index> boundary_out;
  detail::assign_huge(boundary_out, positions.size(), kInvalidIndex);
  for (Index c = 0; c < n_corners; ++c) {
    const Index h = hid[c];
    const Index n = hid[next_corner(c)];
    const Index from = corner_vertex[c];
    const Index to = corner_vertex[next_corner(c)];
    mesh.to_vertex_[h] = Vertex(to);
    mesh.next_[h] = Halfedge(n);
    mesh.prev_[n] = Halfedge(h);
    mesh.face_[h] = Face(c / 3);
    if (c % 3 == 0) mesh.face_halfedge_[c / 3] = Halfedge(h);
    mesh.vertex_halfedge_[from] = Halfedge(h);
    if (glued[c] == kInvalidIndex) {
      mesh.to_vertex_[h ^ 1U] = Vertex(from);
      boundary_out[to] = h ^ 1U;
    }
  }
  // Boundary halfedge b runs to->from of its corner; its successor leaves `from`.
  for (Index v = 0; v < positions.size(); ++v) {
    const Index b = boundary_out[v];
    if (b == kInvalidIndex) continue;
    mesh.vertex_halfedge_[v] = Halfedge(b);
    const Index next = boundary_out[mesh.to_vertex_[b].idx()];
    mesh.next_[b] = Halfedge(next);
    mesh.prev_[next] = Halfedge(b);
  }
  mesh.positions_ = std::move(positions);
  return mesh;
}

BuiltMesh build_mesh(PolygonSoup soup, const BuildOptions& options) {
  BuiltMesh result;
  MeshReport& report = result.report;
  report.input_vertices = soup.points.size();
  report.input_faces = soup.n_faces();
  report.welded_corners = soup.welded_corners;
  check_points(soup, options);
  std::vector<Index> corner_vertex = triangulate(soup, options, result.input_face, report);
  count_degenerate(soup.points, corner_vertex, report);

  const std::size_t n_points = soup.points.size();
  VertexData<Vec3> positions;
  positions.raw() = std::move(soup.points);
  result.input_vertex.resize(n_points);
  std::iota(result.input_vertex.begin(), result.input_vertex.end(), 0);
  std::vector<Index> glued, scratch;
  {
    CornersByVertex out(n_points, corner_vertex);
    glued = glue_edges(corner_vertex, out, options, report);
    split_fans(corner_vertex, out, glued, options, positions, result.input_vertex, report);
    scratch = std::move(out.corners);
  }
  result.mesh = detail::MeshAssembler::assemble(std::move(positions), corner_vertex, glued,
                                                std::move(scratch));
  return result;
}

SurfaceMesh make_mesh(std::vector<Vec3> points, std::span<const std::array<Index, 3>> triangles,
                      std::string_view maker) {
  PolygonSoup soup;
  soup.points = std::move(points);
  soup.indices.reserve(3 * triangles.size());
  soup.face_offsets.reserve(triangles.size() + 1);
  for (const auto& t : triangles) soup.add_face(t);
  // The maker's own mistake, not the user's: no message may point at the input or its options.
  const auto bug = [&](const std::string& fault) {
    return std::logic_error(fmt::format(
        "internal error: {} made an invalid mesh: {} (a reliefseg bug; please report it with the "
        "command and its input)",
        maker, fault));
  };
  BuiltMesh built;
  try {
    built = build_mesh(std::move(soup));
  } catch (const InvalidInput& e) {
    throw bug(e.what());
  }
  const MeshReport& r = built.report;
  if (!r.is_manifold()) {
    throw bug(fmt::format(
        "{} non-manifold edges, {} inconsistently oriented edges, {} non-manifold vertices",
        r.non_manifold_edges, r.inconsistent_edges, r.non_manifold_vertices));
  }
  return std::move(built.mesh);
}

SurfaceMesh reverse_orientation(const SurfaceMesh& mesh) {
  std::vector<std::array<Index, 3>> triangles;
  triangles.reserve(mesh.n_faces());
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    triangles.push_back({c.idx(), b.idx(), a.idx()});
  }
  return make_mesh(mesh.positions().raw(), triangles, "reversing the orientation");
}

}  // namespace reliefseg
