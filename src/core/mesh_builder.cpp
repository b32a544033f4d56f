#include "reliefseg/core/mesh_builder.h"

#include <fmt/format.h>
#include <algorithm>
#include <numeric>

#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace detail {

/// Fills a SurfaceMesh's arrays; the only code that touches them directly.
struct MeshAssembler {
  static SurfaceMesh assemble(VertexData<Vec3> positions, const std::vector<Index>& corner_vertex,
                              const std::vector<Index>& glued);
};

}  // namespace detail

namespace {

using Triangle = std::array<Index, 3>;

std::string prefix(const BuildOptions& options) {
  return options.source.empty() ? std::string() : options.source + ": ";
}

void check_points(const PolygonSoup& soup, const BuildOptions& options) {
  std::size_t bad = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    if (!soup.points[i].allFinite()) {
      if (bad++ == 0) first = i;
    }
  }
  if (bad > 0) {
    throw InvalidInput(fmt::format("{}{} {} NaN or infinite coordinates (first: vertex {})",
                                   prefix(options), bad, bad == 1 ? "vertex has" : "vertices have",
                                   first));
  }
}

void check_face(const PolygonSoup& soup, std::size_t f, const BuildOptions& options) {
  const auto face = soup.face(f);
  if (face.size() < 3) {
    throw InvalidInput(fmt::format("{}face {} has {} vertices; at least 3 needed", prefix(options),
                                   f, face.size()));
  }
  for (Index v : face) {
    if (v >= soup.points.size()) {
      throw InvalidInput(fmt::format("{}face {} refers to vertex {} but there are {} vertices",
                                     prefix(options), f, v, soup.points.size()));
    }
  }
  std::vector<Index> sorted(face.begin(), face.end());
  std::sort(sorted.begin(), sorted.end());
  const auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
  if (repeated != sorted.end()) {
    throw InvalidInput(fmt::format("{}face {} repeats vertex {}", prefix(options), f, *repeated));
  }
}

/// Fan triangulation; fills the map from triangles to input faces.
std::vector<Triangle> triangulate(const PolygonSoup& soup, const BuildOptions& options,
                                  std::vector<Index>& input_face, MeshReport& report) {
  std::vector<Triangle> triangles;
  const std::size_t n_faces = soup.n_faces();
  if (soup.indices.size() > 2 * n_faces) triangles.reserve(soup.indices.size() - 2 * n_faces);
  input_face.reserve(triangles.capacity());
  for (std::size_t f = 0; f < n_faces; ++f) {
    check_face(soup, f, options);
    const auto face = soup.face(f);
    if (face.size() > 3) ++report.triangulated_polygons;
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      triangles.push_back({face[0], face[k], face[k + 1]});
      input_face.push_back(Index(f));
    }
  }
  return triangles;
}

void count_degenerate(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
                      MeshReport& report) {
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Vec3& a = points[triangles[t][0]];
    const Vec3& b = points[triangles[t][1]];
    const Vec3& c = points[triangles[t][2]];
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    // Twice the area over the squared longest edge is the height relative to that edge.
    if (longest == 0 || (b - a).cross(c - a).norm() < 1e-10 * longest) {
      if (report.degenerate_faces++ == 0) report.first_degenerate_face = Index(t);
    }
  }
}

/// Corner halfedges grouped by origin vertex (compressed rows): corner 3t+i is the halfedge
/// of triangle t from its vertex i to vertex i+1, and it starts at corner i's vertex.
struct CornersByVertex {
  std::vector<Index> offsets;
  std::vector<Index> corners;

  CornersByVertex(std::size_t n_vertices, const std::vector<Index>& corner_vertex)
      : offsets(n_vertices + 1, 0), corners(corner_vertex.size()) {
    for (Index v : corner_vertex) ++offsets[v + 1];
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index c = 0; c < corner_vertex.size(); ++c) corners[fill[corner_vertex[c]]++] = c;
  }
  std::span<const Index> of(Index v) const {
    return {corners.data() + offsets[v], corners.data() + offsets[v + 1]};
  }
};

Index next_corner(Index c) {
  return c - c % 3 + (c + 1) % 3;
}

/// Decides which pairs of opposite corner halfedges become one edge: the manifold pairs, and
/// on a non-manifold edge the first a->b with the first b->a; every other one is a boundary.
std::vector<Index> glue_edges(const std::vector<Index>& corner_vertex, const CornersByVertex& out,
                              const BuildOptions& options, MeshReport& report) {
  const Index n = Index(corner_vertex.size());
  std::vector<Index> glued(n, kInvalidIndex);
  for (Index c = 0; c < n; ++c) {
    const Index a = corner_vertex[c];
    const Index b = corner_vertex[next_corner(c)];
    Index same = 0, first_same = kInvalidIndex, reverse = 0, first_reverse = kInvalidIndex;
    for (Index d : out.of(a)) {
      if (corner_vertex[next_corner(d)] == b && same++ == 0) first_same = d;
    }
    for (Index d : out.of(b)) {
      if (corner_vertex[next_corner(d)] == a && reverse++ == 0) first_reverse = d;
    }
    if (first_same == c && reverse > 0) glued[c] = first_reverse;
    if (same + reverse <= 2 && same <= 1 && reverse <= 1) continue;
    // Count each offending undirected edge once, at its lowest corner.
    if (std::min(first_same, first_reverse) != c) continue;
    const bool crowded = same + reverse > 2;
    crowded ? ++report.non_manifold_edges : ++report.inconsistent_edges;
    if (options.non_manifold == NonManifoldPolicy::Refuse) {
      throw InvalidInput(fmt::format(
          "{}{} edge between vertices {} and {} ({} faces); refused (--non-manifold split repairs "
          "it)",
          prefix(options), crowded ? "non-manifold" : "inconsistently oriented", a, b,
          same + reverse));
    }
  }
  return glued;
}

Index find_root(std::vector<Index>& parent, Index c) {
  while (parent[c] != c) {
    parent[c] = parent[parent[c]];
    c = parent[c];
  }
  return c;
}

/// Splits vertices whose corners form several fans (connected through glued edges); returns
/// the new vertex of every corner and extends the positions and the input-vertex map.
std::vector<Index> split_fans(const std::vector<Index>& corner_vertex, const CornersByVertex& out,
                              const std::vector<Index>& glued, const BuildOptions& options,
                              VertexData<Vec3>& positions, std::vector<Index>& input_vertex,
                              MeshReport& report) {
  const Index n = Index(corner_vertex.size());
  std::vector<Index> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (Index c = 0; c < n; ++c) {
    const Index g = glued[c];
    if (g == kInvalidIndex || g < c) continue;
    // c runs a->b and g runs b->a: the corners at a are c and next(g), at b next(c) and g.
    parent[find_root(parent, c)] = find_root(parent, next_corner(g));
    parent[find_root(parent, next_corner(c))] = find_root(parent, g);
  }
  std::vector<Index> new_vertex(corner_vertex);
  std::vector<std::pair<Index, Index>> fans;  // (root, vertex) per vertex, reused
  const Index n_vertices = Index(positions.size());
  for (Index v = 0; v < n_vertices; ++v) {
    const auto corners = out.of(v);
    if (corners.empty()) ++report.isolated_vertices;
    fans.clear();
    for (Index c : corners) {
      const Index root = find_root(parent, c);
      auto it =
          std::find_if(fans.begin(), fans.end(), [&](auto& fan) { return fan.first == root; });
      if (it == fans.end()) {
        Index id = v;
        if (!fans.empty()) {
          if (options.non_manifold == NonManifoldPolicy::Refuse) {
            throw InvalidInput(
                fmt::format("{}non-manifold vertex {} (its faces form several fans); refused "
                            "(--non-manifold split repairs it)",
                            prefix(options), v));
          }
          id = Index(positions.size());
          positions.raw().push_back(positions.raw()[v]);
          input_vertex.push_back(v);
          ++report.added_vertices;
        }
        fans.emplace_back(root, id);
        it = fans.end() - 1;
      }
      new_vertex[c] = it->second;
    }
    if (fans.size() > 1) ++report.non_manifold_vertices;
  }
  return new_vertex;
}

}  // namespace

SurfaceMesh detail::MeshAssembler::assemble(VertexData<Vec3> positions,
                                            const std::vector<Index>& corner_vertex,
                                            const std::vector<Index>& glued) {
  const Index n_corners = Index(corner_vertex.size());
  SurfaceMesh mesh;
  // Halfedge ids: every corner gets one; a glued pair shares an edge, an unglued corner's edge
  // gets a boundary twin.
  std::vector<Index> hid(n_corners, kInvalidIndex);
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
  mesh.to_vertex_.assign(n_halfedges, Vertex());
  mesh.next_.assign(n_halfedges, Halfedge());
  mesh.prev_.assign(n_halfedges, Halfedge());
  mesh.face_.assign(n_halfedges, Face());
  mesh.vertex_halfedge_.assign(positions.size(), Halfedge());
  mesh.face_halfedge_.resize(n_corners / 3);

  std::vector<Index> boundary_out(positions.size(), kInvalidIndex);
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

BuiltMesh build_mesh(const PolygonSoup& soup, const BuildOptions& options) {
  BuiltMesh result;
  MeshReport& report = result.report;
  report.input_vertices = soup.points.size();
  report.input_faces = soup.n_faces();
  report.welded_corners = soup.welded_corners;
  check_points(soup, options);
  const std::vector<Triangle> triangles = triangulate(soup, options, result.input_face, report);
  count_degenerate(soup.points, triangles, report);

  std::vector<Index> corner_vertex(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    std::copy(triangles[t].begin(), triangles[t].end(), corner_vertex.begin() + 3 * t);
  }
  const CornersByVertex out(soup.points.size(), corner_vertex);
  const std::vector<Index> glued = glue_edges(corner_vertex, out, options, report);

  VertexData<Vec3> positions(soup.points.size());
  positions.raw() = soup.points;
  result.input_vertex.resize(soup.points.size());
  std::iota(result.input_vertex.begin(), result.input_vertex.end(), 0);
  const std::vector<Index> new_vertex =
      split_fans(corner_vertex, out, glued, options, positions, result.input_vertex, report);
  result.mesh = detail::MeshAssembler::assemble(std::move(positions), new_vertex, glued);
  return result;
}

SurfaceMesh make_mesh(std::vector<Vec3> points, std::span<const std::array<Index, 3>> triangles) {
  PolygonSoup soup;
  soup.points = std::move(points);
  soup.indices.reserve(3 * triangles.size());
  soup.face_offsets.reserve(triangles.size() + 1);
  for (const auto& t : triangles) soup.add_face(t);
  return build_mesh(soup, {.non_manifold = NonManifoldPolicy::Refuse}).mesh;
}

}  // namespace reliefseg
