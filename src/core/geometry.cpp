#include "reliefseg/core/geometry.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/topology.h"

namespace reliefseg {

namespace {

Vec3 face_cross(const SurfaceMesh& mesh, Face f) {
  const auto [a, b, c] = mesh.face_vertices(f);
  const Vec3& pa = mesh.position(a);
  return (mesh.position(b) - pa).cross(mesh.position(c) - pa);
}

/// Interior angle of the face of outgoing halfedge h at its origin.
double corner_angle(const SurfaceMesh& mesh, Halfedge h) {
  const Vec3& p = mesh.position(mesh.from_vertex(h));
  const Vec3 u = mesh.position(mesh.to_vertex(h)) - p;
  const Vec3 w = mesh.position(mesh.from_vertex(mesh.prev(h))) - p;
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

}  // namespace

Vec3 face_normal(const SurfaceMesh& mesh, Face f) {
  const Vec3 n = face_cross(mesh, f);
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : Vec3::Zero();
}

double face_area(const SurfaceMesh& mesh, Face f) {
  return 0.5 * face_cross(mesh, f).norm();
}

Vec3 face_centroid(const SurfaceMesh& mesh, Face f) {
  const auto [a, b, c] = mesh.face_vertices(f);
  return (mesh.position(a) + mesh.position(b) + mesh.position(c)) / 3.0;
}

FaceData<Vec3> face_normals(const SurfaceMesh& mesh) {
  FaceData<Vec3> normals(mesh);
  for (Face f : mesh.faces()) normals[f] = face_normal(mesh, f);
  return normals;
}

FaceData<double> face_areas(const SurfaceMesh& mesh) {
  FaceData<double> areas(mesh);
  for (Face f : mesh.faces()) areas[f] = face_area(mesh, f);
  return areas;
}

double surface_area(const SurfaceMesh& mesh) {
  double area = 0;
  for (Face f : mesh.faces()) area += face_area(mesh, f);
  return area;
}

VertexData<Vec3> vertex_normals(const SurfaceMesh& mesh, NormalWeighting weighting) {
  VertexData<Vec3> normals(mesh, Vec3::Zero());
  const std::int64_t n = mesh.n_vertices();
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vertex v{Index(i)};
    Vec3 sum = Vec3::Zero();
    for (Halfedge h : mesh.outgoing_halfedges(v)) {
      if (mesh.is_boundary(h)) continue;
      const Face f = mesh.face(h);
      sum += weighting == NormalWeighting::Area
                 ? face_cross(mesh, f)
                 : Vec3(corner_angle(mesh, h) * face_normal(mesh, f));
    }
    const double length = sum.norm();
    if (length > 0) normals[v] = sum / length;
  }
  return normals;
}

VertexData<double> vertex_areas(const SurfaceMesh& mesh) {
  VertexData<double> area(mesh, 0.0);
  for (Face f : mesh.faces()) {
    const double third = face_area(mesh, f) / 3;
    for (Vertex v : mesh.face_vertices(f)) area[v] += third;
  }
  return area;
}

EdgeData<double> edge_lengths(const SurfaceMesh& mesh) {
  EdgeData<double> lengths(mesh);
  for (Edge e : mesh.edges()) lengths[e] = edge_length(mesh, e);
  return lengths;
}

void check_edge_lengths(const SurfaceMesh& mesh, const EdgeData<double>& lengths,
                        std::string_view who) {
  if (lengths.size() != mesh.n_edges()) {
    throw InvalidInput(
        fmt::format("{}: {} edge lengths given for {} edges", who, lengths.size(), mesh.n_edges()));
  }
  for (Edge e : mesh.edges()) {
    if (!(lengths[e] >= 0) || !std::isfinite(lengths[e])) {
      throw InvalidInput(fmt::format("{}: edge {} has length {}", who, e.idx(), lengths[e]));
    }
  }
}

double mean_edge_length(const SurfaceMesh& mesh) {
  if (mesh.n_edges() == 0) return 0;
  double sum = 0;
  for (Edge e : mesh.edges()) sum += edge_length(mesh, e);
  return sum / double(mesh.n_edges());
}

double mean_edge_length(const SurfaceMesh& mesh, std::span<const Vertex> near) {
  if (near.empty()) return mean_edge_length(mesh);
  const Components parts = connected_components(mesh);
  std::vector<char> kept(parts.count, 0);
  for (Vertex v : near) kept[parts.vertex_component[v]] = 1;
  double sum = 0;
  std::size_t count = 0;
  for (Edge e : mesh.edges()) {  // in edge order, as above: the same sum when all are kept
    if (!kept[parts.vertex_component[mesh.from_vertex(mesh.halfedge(e, 0))]]) continue;
    sum += edge_length(mesh, e);
    ++count;
  }
  return count > 0 ? sum / double(count) : 0;
}

Eigen::AlignedBox3d bounding_box(const SurfaceMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (Vertex v : mesh.vertices()) box.extend(mesh.position(v));
  return box;
}

}  // namespace reliefseg
