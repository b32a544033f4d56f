#include "reliefseg/relief/cut_mesh.h"

#include <fmt/format.h>

#include <cmath>

#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

/// One side's polygon soup, with the input vertices and edge crossings it has taken so far.
class Side {
 public:
  explicit Side(const SurfaceMesh& mesh)
      : mesh_(mesh),
        vertex_(mesh.n_vertices(), kInvalidIndex),
        edge_(mesh.n_edges(), kInvalidIndex) {}

  Index vertex(Vertex v) {
    Index& id = vertex_[v.idx()];
    if (id == kInvalidIndex) id = add(mesh_.position(v));
    return id;
  }
  Index crossing(Halfedge h, const Vec3& point) {
    Index& id = edge_[mesh_.edge(h).idx()];
    if (id == kInvalidIndex) id = add(point);
    return id;
  }
  void face(std::initializer_list<Index> corners) {
    soup_.add_face(std::span<const Index>(corners.begin(), corners.size()));
  }
  BuiltMesh build() { return build_mesh(std::move(soup_)); }

 private:
  Index add(const Vec3& p) {
    soup_.points.push_back(p);
    return Index(soup_.points.size() - 1);
  }
  const SurfaceMesh& mesh_;
  std::vector<Index> vertex_, edge_;
  PolygonSoup soup_;
};

}  // namespace

CutMeshes cut_along_zero_set(const SurfaceMesh& mesh, const VertexData<double>& field) {
  if (field.size() != mesh.n_vertices()) {
    throw InvalidInput(
        fmt::format("{} field values for a mesh of {} vertices", field.size(), mesh.n_vertices()));
  }
  for (Vertex v : mesh.vertices()) {
    if (!std::isfinite(field[v])) {
      throw InvalidInput(fmt::format("the field is not finite at vertex {}", v.idx()));
    }
  }
  Side relief(mesh), background(mesh);
  auto positive = [&](Vertex v) { return field[v] >= 0; };
  for (Face f : mesh.faces()) {
    // The face's halfedges in winding order, h[k] from corner k to corner k + 1.
    const Halfedge h0 = mesh.halfedge(f);
    const std::array<Halfedge, 3> h{h0, mesh.next(h0), mesh.next(mesh.next(h0))};
    std::array<Vertex, 3> c{mesh.from_vertex(h[0]), mesh.from_vertex(h[1]), mesh.from_vertex(h[2])};
    const int count = int(positive(c[0])) + int(positive(c[1])) + int(positive(c[2]));
    if (count == 0 || count == 3) {
      Side& side = count == 3 ? relief : background;
      side.face({side.vertex(c[0]), side.vertex(c[1]), side.vertex(c[2])});
      continue;
    }
    // Rotate so that corner 0 is alone on its side; winding is kept.
    int alone = 0;
    for (int k = 0; k < 3; ++k) {
      const bool p = positive(c[std::size_t(k)]);
      if ((count == 1 && p) || (count == 2 && !p)) alone = k;
    }
    const Vertex a = c[std::size_t(alone)], b = c[std::size_t((alone + 1) % 3)],
                 d = c[std::size_t((alone + 2) % 3)];
    const Halfedge ab = h[std::size_t(alone)], da = h[std::size_t((alone + 2) % 3)];
    auto cross = [&](Vertex from, Vertex to) {
      const double t = field[from] / (field[from] - field[to]);
      return Vec3((1 - t) * mesh.position(from) + t * mesh.position(to));
    };
    const Vec3 p_ab = cross(a, b), p_ad = cross(a, d);
    Side& lone = positive(a) ? relief : background;
    Side& rest = positive(a) ? background : relief;
    lone.face({lone.vertex(a), lone.crossing(ab, p_ab), lone.crossing(da, p_ad)});
    const Index q_ab = rest.crossing(ab, p_ab), q_ad = rest.crossing(da, p_ad);
    rest.face({q_ab, rest.vertex(b), rest.vertex(d)});
    rest.face({q_ab, rest.vertex(d), q_ad});
  }
  return {relief.build(), background.build()};
}

}  // namespace reliefseg
