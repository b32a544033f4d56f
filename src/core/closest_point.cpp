#include "reliefseg/core/closest_point.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

namespace {

constexpr Index kLeafSize = 4;

/// Barycentric coordinates of the point of triangle (a, b, c) closest to p (Ericson,
/// Real-Time Collision Detection, §5.1.5); degenerate triangles fall on their edges.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 - d3 > 0 ? d1 / (d1 - d3) : 0;
    return {1 - v, v, 0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 - d6 > 0 ? d2 / (d2 - d6) : 0;
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double denom = (d4 - d3) + (d5 - d6);
    const double w = denom > 0 ? (d4 - d3) / denom : 0;
    return {0, 1 - w, w};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) return {1, 0, 0};
  const double v = vb / sum, w = vc / sum;
  return {1 - v - w, v, w};
}

/// The point of the triangle with corners `corners` nearest p: its barycentric coordinates
/// and position.
std::pair<Vec3, Vec3> nearest_on_triangle(const SurfaceMesh& mesh, const Vec3& p,
                                          const std::array<Vertex, 3>& corners) {
  const Vec3& pa = mesh.position(corners[0]);
  const Vec3& pb = mesh.position(corners[1]);
  const Vec3& pc = mesh.position(corners[2]);
  const Vec3 bary = closest_on_triangle(p, pa, pb, pc);
  return {bary, bary[0] * pa + bary[1] * pb + bary[2] * pc};
}

}  // namespace

ClosestPointQuery::ClosestPointQuery(const SurfaceMesh& mesh) : mesh_(mesh) {
  if (mesh.n_faces() == 0) throw InvalidInput("closest point query on a mesh without faces");
  faces_.reserve(mesh.n_faces());
  std::vector<Vec3> centroids(mesh.n_faces());
  for (Face f : mesh.faces()) {
    faces_.push_back(f);
    centroids[f.idx()] = face_centroid(mesh, f);
  }
  nodes_.reserve(2 * mesh.n_faces() / kLeafSize + 2);
  nodes_.emplace_back();
  build(0, 0, Index(faces_.size()), centroids);
  corners_.reserve(faces_.size());
  for (Face f : faces_) corners_.push_back(mesh.face_vertices(f));
}

void ClosestPointQuery::build(Index node, Index begin, Index end,
                              const std::vector<Vec3>& centroids) {
  Eigen::AlignedBox3d box, centre_box;
  for (Index i = begin; i < end; ++i) {
    for (Vertex v : mesh_.face_vertices(faces_[i])) box.extend(mesh_.position(v));
    centre_box.extend(centroids[faces_[i].idx()]);
  }
  nodes_[node].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  int axis = 0;
  centre_box.sizes().maxCoeff(&axis);
  const Index middle = begin + (end - begin) / 2;
  std::nth_element(
      faces_.begin() + begin, faces_.begin() + middle, faces_.begin() + end,
      [&](Face x, Face y) { return centroids[x.idx()][axis] < centroids[y.idx()][axis]; });
  const Index left = Index(nodes_.size());
  nodes_[node].first = left;
  nodes_.resize(nodes_.size() + 2);
  build(left, begin, middle, centroids);
  build(left + 1, middle, end, centroids);
}

ClosestPoint ClosestPointQuery::closest(const Vec3& p) const {
  return search(p, {.distance = std::numeric_limits<double>::infinity()});
}

ClosestPoint ClosestPointQuery::on_face(const Vec3& p, Face f) const {
  const auto [bary, q] = nearest_on_triangle(mesh_, p, mesh_.face_vertices(f));
  return {{f, bary}, q, (q - p).norm()};
}

ClosestPoint ClosestPointQuery::closest(const Vec3& p, Face hint) const {
  return search(p, on_face(p, hint));
}

ClosestPoint ClosestPointQuery::closest_near(const Vec3& p, Face start) const {
  ClosestPoint best = on_face(p, start);
  Face previous;  // the face whose neighbours the last round tried: not nearer than best
  auto try_face = [&](Face g) {
    if (!g.is_valid() || g == best.point.face || g == previous) return false;
    const ClosestPoint c = on_face(p, g);
    if (!(c.distance < best.distance)) return false;
    best = c;
    return true;
  };
  for (bool nearer = true; nearer;) {
    nearer = false;
    const Face current = best.point.face;
    for (Face g : mesh_.face_neighbours(current)) nearer = try_face(g) || nearer;
    // Stuck at a corner of the face: the nearer face may share only that corner.
    const Vec3& bary = best.point.bary;
    if (!nearer && (bary.array() > 0).count() == 1) {
      Index corner = 0;
      bary.maxCoeff(&corner);
      const Vertex v = mesh_.face_vertices(best.point.face)[std::size_t(corner)];
      for (Halfedge h : mesh_.outgoing_halfedges(v)) nearer = try_face(mesh_.face(h)) || nearer;
    }
    previous = current;
  }
  return best;
}

ClosestPoint ClosestPointQuery::search(const Vec3& p, ClosestPoint best) const {
  double best_squared = best.distance * best.distance;
  // Depth-first, nearer child first, each entry with its box's squared distance. The tree is
  // balanced (median splits), so the stack holds at most one entry per level plus one.
  std::array<std::pair<double, Index>, 128> stack;
  std::size_t top = 0;
  stack[top++] = {nodes_[0].box.squaredExteriorDistance(p), 0};
  while (top > 0) {
    const auto [box_squared, index] = stack[--top];
    if (box_squared >= best_squared) continue;
    const Node& node = nodes_[index];
    if (node.count == 0) {
      const double left = nodes_[node.first].box.squaredExteriorDistance(p);
      const double right = nodes_[node.first + 1].box.squaredExteriorDistance(p);
      if (left <= right) {
        stack[top++] = {right, node.first + 1};
        stack[top++] = {left, node.first};
      } else {
        stack[top++] = {left, node.first};
        stack[top++] = {right, node.first + 1};
      }
      continue;
    }
    for (Index i = node.first; i < node.first + node.count; ++i) {
      const auto [bary, q] = nearest_on_triangle(mesh_, p, corners_[i]);
      const double squared = (q - p).squaredNorm();
      if (squared < best_squared) {
        best_squared = squared;
        best = {{faces_[i], bary}, q, 0};
      }
    }
  }
  best.distance = std::sqrt(best_squared);
  return best;
}

MeshBorder::MeshBorder(const SurfaceMesh& mesh) {
  for (Halfedge h : mesh.halfedges()) {
    if (!mesh.is_boundary(h)) continue;
    segments_.push_back({mesh.position(mesh.from_vertex(h)), mesh.position(mesh.to_vertex(h))});
  }
}

Vec3 MeshBorder::nearest(const Vec3& p) const {
  Vec3 best = p;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : segments_) {
    const Vec3 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    const Vec3 q = a + t * ab;
    if ((q - p).norm() < best_distance) best_distance = (q - p).norm(), best = q;
  }
  return best;
}

std::vector<Index> closest_faces(const SurfaceMesh& from, const SurfaceMesh& onto) {
  return closest_faces(from, ClosestPointQuery(onto));
}

std::vector<Index> closest_faces(const SurfaceMesh& from, const ClosestPointQuery& query) {
  std::vector<Index> out(from.n_faces());
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < from.n_faces(); ++i) {
    errors.run([&] { out[i] = query.closest(face_centroid(from, Face(i))).point.face.idx(); });
  }
  errors.rethrow();
  return out;
}

}  // namespace reliefseg
