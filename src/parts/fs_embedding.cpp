#include "reliefseg/parts/fs_embedding.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/texture/local_properties.h"

namespace reliefseg {

namespace {

/// The vertices within two edges of v, v excluded; `mark` is all kInvalidIndex on entry and on
/// return.
void two_ring(const SurfaceMesh& mesh, Vertex v, std::vector<Vertex>& ring,
              std::vector<Index>& mark) {
  ring.clear();
  mark[v.idx()] = v.idx();
  for (Vertex a : mesh.one_ring(v)) {
    if (mark[a.idx()] != v.idx()) ring.push_back(a), mark[a.idx()] = v.idx();
  }
  const std::size_t first = ring.size();
  for (std::size_t i = 0; i < first; ++i) {
    for (Vertex b : mesh.one_ring(ring[i])) {
      if (mark[b.idx()] != v.idx()) ring.push_back(b), mark[b.idx()] = v.idx();
    }
  }
  mark[v.idx()] = kInvalidIndex;
  for (Vertex a : ring) mark[a.idx()] = kInvalidIndex;
}

/// Patch normals (see fs_embedding): the grid's cubes are keyed by their three integer
/// coordinates, 21 bits each.
class PatchNormals {
 public:
  PatchNormals(const SurfaceMesh& mesh, const Vec3& origin, double radius)
      : mesh_(mesh), origin_(origin), side_(2 * radius) {
    // Two passes in face order (serial, so that the sums do not depend on the thread count):
    // the tensors give each cube its axis, then the normals are summed on either side of it.
    std::vector<Eigen::Matrix3d> tensors;
    for (Face f : mesh.faces()) {
      const auto [n, cube] = face(f);
      const auto [it, added] = index_.try_emplace(cube, Index(tensors.size()));
      if (added) tensors.push_back(Eigen::Matrix3d::Zero());
      tensors[it->second] += n * n.transpose() / std::max(n.norm(), 1e-300);
    }
    std::vector<Vec3> axes(tensors.size());
    for (std::size_t c = 0; c < tensors.size(); ++c) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensors[c]);
      axes[c] = solver.eigenvectors().col(2);
    }
    halves_.assign(tensors.size(), {Vec3::Zero(), Vec3::Zero()});
    for (Face f : mesh.faces()) {
      const auto [n, cube] = face(f);
      const Index c = index_.at(cube);
      halves_[c][n.dot(axes[c]) >= 0 ? 0 : 1] += n;
    }
  }

  /// The blended normal at v, whose one-ring normal is `own`: the halves facing the blend of
  /// all of them, or facing `own` where that blend is under half their total (the halves
  /// cancel: the two sides of a thin wall). A one-ring normal turned over by noise would take
  /// the few faces noise turned over too, so it decides only where the blend cannot.
  Vec3 at(Vertex v, const Vec3& own) const {
    const Eigen::Array3d u = (mesh_.position(v) - origin_).array() / side_ - 0.5;
    const Eigen::Array3d low = u.floor();
    const Eigen::Array3d t = u - low;
    std::array<std::pair<double, Index>, 8> cubes{};  // weight and cube, kInvalidIndex if none
    Vec3 blend = Vec3::Zero();
    double total = 0;
    for (int corner = 0; corner < 8; ++corner) {
      double weight = 1;
      std::array<std::int64_t, 3> cube{};
      for (int axis = 0; axis < 3; ++axis) {
        const bool up = (corner >> axis) & 1;
        weight *= up ? t[axis] : 1 - t[axis];
        cube[axis] = std::int64_t(low[axis]) + up;
      }
      const auto it =
          std::min({cube[0], cube[1], cube[2]}) < 0 ? index_.end() : index_.find(key(cube));
      cubes[corner] = {weight, it == index_.end() ? kInvalidIndex : it->second};
      if (it == index_.end()) continue;
      for (const Vec3& half : halves_[it->second]) {
        blend += weight * half;
        total += weight * half.norm();
      }
    }
    const Vec3 reference = blend.norm() >= 0.5 * total ? blend : own;
    Vec3 sum = Vec3::Zero();
    for (const auto& [weight, c] : cubes) {
      if (c == kInvalidIndex) continue;
      for (const Vec3& half : halves_[c]) {
        if (half.dot(reference) > 0) sum += weight * half;
      }
    }
    return sum.squaredNorm() > 0 ? Vec3(sum.normalized()) : own;
  }

 private:
  static std::uint64_t key(const std::array<std::int64_t, 3>& cube) {
    return std::uint64_t(cube[0]) << 42 | std::uint64_t(cube[1]) << 21 | std::uint64_t(cube[2]);
  }

  /// f's area-weighted normal (twice its area long) and the key of the cube of its centroid.
  std::pair<Vec3, std::uint64_t> face(Face f) const {
    const auto [a, b, c] = mesh_.face_vertices(f);
    const Vec3 &pa = mesh_.position(a), &pb = mesh_.position(b), &pc = mesh_.position(c);
    const Eigen::Array3d u = ((pa + pb + pc) / 3 - origin_).array() / side_;
    std::array<std::int64_t, 3> cube{};
    for (int axis = 0; axis < 3; ++axis)
      cube[axis] = std::max<std::int64_t>(0, std::int64_t(u[axis]));
    return {(pb - pa).cross(pc - pa), key(cube)};
  }

  const SurfaceMesh& mesh_;
  Vec3 origin_;
  double side_;  ///< of a cube
  std::unordered_map<std::uint64_t, Index> index_;
  std::vector<std::array<Vec3, 2>> halves_;
};

}  // namespace

Vec6 FsEmbedding::point(const SurfaceMesh& mesh, const SurfacePoint& p) const {
  return interpolate(mesh, points, p);
}

Vec6 FsEmbedding::point(const Vec3& position, const Vec3& normal) const {
  Vec6 x;
  x << scale * (position - origin), sensitivity * normal;
  return x;
}

FsEmbedding fs_embedding(const SurfaceMesh& mesh, const FsEmbeddingOptions& options) {
  if (mesh.n_faces() == 0) throw InvalidInput("feature-sensitive embedding: the mesh has no faces");
  if (!(options.sensitivity >= 0) || !std::isfinite(options.sensitivity)) {
    throw InvalidInput(
        fmt::format("feature-sensitive embedding: sensitivity w = {} must be finite and >= 0",
                    options.sensitivity));
  }
  const Eigen::AlignedBox3d box = bounding_box(mesh);
  const double side = box.sizes().maxCoeff();
  if (!(side > 0)) throw InvalidInput("feature-sensitive embedding: the mesh has zero extent");

  FsEmbedding e;
  e.origin = box.min();
  e.scale = 1.0 / side;
  e.sensitivity = options.sensitivity;
  e.normals = vertex_normals(mesh, NormalWeighting::Angle);
  if (options.normals == FsNormals::QuadricFit) {
    e.estimate = FsNormals::QuadricFit;
    VertexData<Vec3> fitted(mesh, Vec3::Zero());
    const auto n = std::ptrdiff_t(mesh.n_vertices());
    detail::ParallelErrors errors;
#pragma omp parallel
    {
      std::vector<Vertex> ring;
      std::vector<Index> mark(mesh.n_vertices(), kInvalidIndex);
#pragma omp for schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        errors.run([&] {
          // The normal of the paraboloid fitted to the 2-ring at its apex; the 1-ring normal
          // where the fit has no linear terms (fewer than 6 neighbours) or fails.
          const Vertex v{Index(i)};
          two_ring(mesh, v, ring, mark);
          const std::optional<Paraboloid> f = fit_paraboloid(mesh, e.normals, v, ring);
          fitted[v] =
              f ? Vec3((e.normals[v] - f->d * f->t1 - f->e * f->t2).normalized()) : e.normals[v];
        });
      }
    }
    errors.rethrow();
    e.normals = std::move(fitted);
  } else if (options.normals == FsNormals::Patch) {
    // 21 bits a coordinate: the box at most 2^20 radii wide leaves room for the blend's cubes.
    if (!(options.patch_radius > 0) || !(side / options.patch_radius < double(1 << 20))) {
      throw InvalidInput(fmt::format(
          "feature-sensitive embedding: patch radius {} must be positive and at least 2^-20 of "
          "the bounding box's longest side {}",
          options.patch_radius, side));
    }
    e.estimate = FsNormals::Patch;
    e.patch_radius = options.patch_radius;
    const PatchNormals patches(mesh, e.origin, options.patch_radius);
    VertexData<Vec3> blended(mesh, Vec3::Zero());
    const auto n = std::ptrdiff_t(mesh.n_vertices());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const Vertex v{Index(i)};
      blended[v] = patches.at(v, e.normals[v]);
    }
    e.normals = std::move(blended);
  }
  e.points = VertexData<Vec6>(mesh);
  for (Vertex v : mesh.vertices()) e.points[v] = e.point(mesh.position(v), e.normals[v]);
  return e;
}

EdgeData<double> fs_edge_lengths(const SurfaceMesh& mesh, const FsEmbedding& embedding) {
  EdgeData<double> lengths(mesh);
  for (Edge e : mesh.edges()) {
    const Halfedge h = mesh.halfedge(e, 0);
    lengths[e] =
        (embedding.points[mesh.to_vertex(h)] - embedding.points[mesh.from_vertex(h)]).norm();
  }
  return lengths;
}

double triangle_area(const Vec6& a, const Vec6& b, const Vec6& c) {
  const Vec6 u = b - a, w = c - a;
  const double gram = u.squaredNorm() * w.squaredNorm() - std::pow(u.dot(w), 2);
  return 0.5 * std::sqrt(std::max(gram, 0.0));
}

}  // namespace reliefseg
