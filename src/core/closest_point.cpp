#include "reliefseg/core/closest_point.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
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

struct ClosestPointQuery::Entry {
  Eigen::Vector3f centroid;  ///< float: it only places the splits
  Face face;
};

namespace {

/// Subtrees of more faces than this are built as their own OpenMP task.
constexpr Index kTaskFaces = 1 << 15;

/// The nodes under a node of `n` faces, split at the median down to leaves of kLeafSize; `memo`
/// keeps them by n for every node size below (a level's nodes have at most two sizes).
Index descendants(Index n, std::unordered_map<Index, Index>& memo) {
  if (n <= kLeafSize) return 0;
  if (const auto it = memo.find(n); it != memo.end()) return it->second;
  const Index count = 2 + descendants(n / 2, memo) + descendants(n - n / 2, memo);
  memo.emplace(n, count);
  return count;
}

}  // namespace

ClosestPointQuery::ClosestPointQuery(const SurfaceMesh& mesh) : mesh_(mesh) {
  if (mesh.n_faces() == 0) throw InvalidInput("closest point query on a mesh without faces");
  const Index n = Index(mesh.n_faces());
  std::vector<Entry> entries(n);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) entries[i] = {face_centroid(mesh, Face(i)).cast<float>(), Face(i)};
  // Every node's place is known before it is built (a node's children side by side, then the
  // left child's descendants, then the right's), so subtrees build in parallel, and the tree
  // is the same whatever the thread count.
  std::unordered_map<Index, Index> counts;
  nodes_.resize(1 + descendants(n, counts));
  faces_.resize(n);
  corners_.resize(n);
#pragma omp parallel
#pragma omp single
  build(0, 1, 0, n, entries, counts);
}

void ClosestPointQuery::build(Index node, Index children, Index begin, Index end,
                              std::vector<Entry>& entries,
                              const std::unordered_map<Index, Index>& descendants) {
  Node& out = nodes_[node];
  if (end - begin <= kLeafSize) {
    out.first = begin;
    out.count = end - begin;
    for (Index i = begin; i < end; ++i) {
      faces_[i] = entries[i].face;
      corners_[i] = mesh_.face_vertices(faces_[i]);
      for (Vertex v : corners_[i]) out.box.extend(mesh_.position(v));
    }
    return;
  }
  Eigen::AlignedBox3f centres;
  for (Index i = begin; i < end; ++i) centres.extend(entries[i].centroid);
  int axis = 0;
  centres.sizes().maxCoeff(&axis);
  const Index middle = begin + (end - begin) / 2;
  std::nth_element(
      entries.begin() + begin, entries.begin() + middle, entries.begin() + end,
      [axis](const Entry& x, const Entry& y) { return x.centroid[axis] < y.centroid[axis]; });
  out.first = children;
  out.count = 0;
  const Index left = children + 2;
  const Index right = left + (middle - begin <= kLeafSize ? 0 : descendants.at(middle - begin));
  if (end - begin > kTaskFaces) {
#pragma omp task default(shared)
    build(children, left, begin, middle, entries, descendants);
    build(children + 1, right, middle, end, entries, descendants);
#pragma omp taskwait
  } else {
    build(children, left, begin, middle, entries, descendants);
    build(children + 1, right, middle, end, entries, descendants);
  }
  out.box = nodes_[children].box.merged(nodes_[children + 1].box);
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
    const Vec3 q = nearest_on_segment(p, a, b);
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
