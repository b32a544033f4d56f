#include "reliefseg/parts/triangle_distance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/kd_tree.h"

namespace reliefseg {

namespace {

using TextureVector = Eigen::Vector4d;

/// Below this mean a curvature or texture term (both of order 1 where they measure anything)
/// is rounding noise, and normalising by it would amplify that noise.
constexpr double kNegligible = 1e-9;

/// Eq. 7's vector for one side of an edge: area-weighted statistics of the samples within the
/// radius of one triangle's centroid on its side of the edge, reached from a start sample through
/// such samples. Reused per thread.
class SideSampler {
 public:
  SideSampler(const TextureSamples& samples, double radius, double deviation_weight)
      : samples_(samples),
        radius_(radius),
        deviation_weight_(deviation_weight),
        stamp_of_(samples.size(), 0) {}

  /// The vector of the side of edge (a, b) where `centroid` lies, walked from `start` (taken
  /// only if on that side); `across` (if valid) is never taken nor walked through.
  TextureVector sample(const Vec3& a, const Vec3& b, const Vec3& centroid, Index start,
                       Index across) {
    ++stamp_;
    if (across != kInvalidIndex) stamp_of_[across] = stamp_;
    const Vec3 midpoint = 0.5 * (a + b);
    const Vec3 side = centroid - midpoint;
    const double r2 = radius_ * radius_;
    const auto inside = [&](Index i) {
      const Vec3& p = samples_.positions[i];
      return (p - midpoint).dot(side) > 0 && (p - centroid).squaredNorm() <= r2;
    };
    queue_.assign({start});
    stamp_of_[start] = stamp_;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const Index i = queue_[head];
      for (std::size_t k = samples_.offsets[i]; k < samples_.offsets[i + 1]; ++k) {
        const Index j = samples_.neighbours[k];
        if (stamp_of_[j] == stamp_) continue;
        stamp_of_[j] = stamp_;
        if (inside(j)) queue_.push_back(j);
      }
    }
    const std::span<const Index> taken(queue_.begin() + (inside(start) ? 0 : 1), queue_.end());
    // Two passes, so that a constant property has exactly zero deviation.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero(), variance = Eigen::Vector2d::Zero();
    double weight = 0;
    for (const Index i : taken) {
      mean += samples_.areas[i] * samples_.values[i], weight += samples_.areas[i];
    }
    if (!(weight > 0)) return {samples_.values[start].x(), samples_.values[start].y(), 0, 0};
    mean /= weight;
    for (const Index i : taken) {
      variance += samples_.areas[i] * (samples_.values[i] - mean).cwiseAbs2();
    }
    const Eigen::Vector2d deviation = deviation_weight_ * (variance / weight).cwiseSqrt();
    return {mean.x(), mean.y(), deviation.x(), deviation.y()};
  }

 private:
  const TextureSamples& samples_;
  const double radius_;
  const double deviation_weight_;
  std::vector<unsigned> stamp_of_;
  unsigned stamp_ = 0;
  std::vector<Index> queue_;
};

void check(const TriangleDistanceOptions& o) {
  const double c1 = o.geodesic_weight, c2 = o.curvature_weight;
  if (!(c1 >= 0) || !(c2 >= 0) || !(c1 + c2 <= 1 + 1e-12)) {
    throw InvalidInput("triangle distances: weights c1, c2 must be >= 0 with c1 + c2 <= 1");
  }
  if (!(o.convex_weight > 0 && o.convex_weight <= 1)) {
    throw InvalidInput("triangle distances: the convex weight eta must be in (0, 1]");
  }
  if (!(o.sigmoid_threshold > 0)) throw InvalidInput("triangle distances: c must be positive");
  if (!(o.texture_radius >= 0)) {
    throw InvalidInput("triangle distances: the texture radius must be >= 0");
  }
  if (!(o.deviation_weight >= 0)) {
    throw InvalidInput("triangle distances: the deviation weight must be >= 0");
  }
  if (!(o.texture_floor >= 0)) {
    throw InvalidInput("triangle distances: the texture floor must be >= 0");
  }
}

void check(const TextureSamples& t) {
  const std::size_t n = t.size();
  bool ok = n > 0 && t.values.size() == n && t.areas.size() == n && t.offsets.size() == n + 1 &&
            t.offsets.front() == 0 && t.offsets.back() == t.neighbours.size();
  for (std::size_t i = 0; ok && i < n; ++i) ok = t.offsets[i] <= t.offsets[i + 1];
  for (std::size_t k = 0; ok && k < t.neighbours.size(); ++k) ok = t.neighbours[k] < n;
  if (!ok) throw InvalidInput("triangle distances: the texture samples are empty or inconsistent");
}

/// The FS mesh's own triangles, as the paper samples them: each at its centroid, with the mean
/// of its corners' distortion and its area; neighbours across edges.
TextureSamples face_samples(const FsMesh& fs, const VertexData<VertexDistortion>& distortion) {
  const SurfaceMesh& mesh = fs.mesh;
  TextureSamples t;
  t.offsets.push_back(0);
  for (const Face f : mesh.faces()) {
    t.positions.push_back(face_centroid(mesh, f));
    t.areas.push_back(face_area(mesh, f));
    Eigen::Vector2d value = Eigen::Vector2d::Zero();
    for (const Vertex v : mesh.face_vertices(f)) {
      value += Eigen::Vector2d(distortion[v].lambda_min, distortion[v].radius_ratio) / 3;
    }
    t.values.push_back(value);
    for (const Face g : mesh.face_neighbours(f)) {
      if (g.is_valid()) t.neighbours.push_back(g.idx());
    }
    t.offsets.push_back(t.neighbours.size());
  }
  return t;
}

/// `own_faces`: the samples are the FS mesh's faces, in order; then each side is walked from the
/// face itself and the face across the edge is never taken, even where a sharp fold puts its
/// centroid on the side. Other samples are walked from the one nearest the centroid.
TriangleDistances adjacent_distances(const FsMesh& fs,
                                     const VertexData<VertexDistortion>& distortion,
                                     const TextureSamples& samples, bool own_faces,
                                     const TriangleDistanceOptions& options) {
  const SurfaceMesh& mesh = fs.mesh;
  const VertexData<Vec3> vertex_normal = vertex_normals(mesh);
  const FaceData<Vec3> normal = face_normals(mesh);
  FaceData<Vec3> centroid(mesh.n_faces());
  for (const Face f : mesh.faces()) centroid[f] = face_centroid(mesh, f);
  std::optional<VertexKdTree> tree;
  if (!own_faces) tree.emplace(samples.positions);
  const double radius =
      options.texture_radius > 0 ? options.texture_radius : 4 * mean_edge_length(mesh);

  const std::size_t n = 3 * mesh.n_faces();
  std::vector<double> geodesic(n, 0), curvature(n, 0);
  std::vector<TextureVector> side_vector(n);
  const double c = options.sigmoid_threshold;
  const auto sigmoid = [c](double x) {
    return 1 - std::cos(std::numbers::pi / 2 * std::min(std::max(x, 0.0), c) / c);
  };
  // Halfedge i of face f is slot 3f + i, in the order of the face's halfedge cycle.
  std::vector<Halfedge> slot_halfedge(n);
  for (const Face f : mesh.faces()) {
    Halfedge h = mesh.halfedge(f);
    for (int i = 0; i < 3; ++i, h = mesh.next(h)) slot_halfedge[3 * f.idx() + i] = h;
  }
  detail::ParallelErrors errors;
#pragma omp parallel
  {
    std::optional<SideSampler> sampler;
    errors.run([&] { sampler.emplace(samples, radius, options.deviation_weight); });
#pragma omp for schedule(static)
    for (std::size_t s = 0; s < n; ++s) {
      errors.run([&] {
        const Halfedge h = slot_halfedge[s];
        const Face f = mesh.face(h);
        const Vec3 a = mesh.position(mesh.from_vertex(h)), b = mesh.position(mesh.to_vertex(h));
        const Halfedge o = mesh.opposite(h);
        const Face g = mesh.face(o);  // invalid across the border
        const Index start = own_faces ? f.idx() : tree->nearest(centroid[f]).vertex.idx();
        side_vector[s] = sampler->sample(a, b, centroid[f], start,
                                         own_faces && g.is_valid() ? g.idx() : kInvalidIndex);
        if (!g.is_valid()) return;
        const Vec3 mid = 0.5 * (a + b);
        geodesic[s] = (centroid[f] - mid).norm() + (centroid[g] - mid).norm();
        const Vertex apex_f = mesh.to_vertex(mesh.next(h)), apex_g = mesh.to_vertex(mesh.next(o));
        const Vec3 along = (b - a).normalized();
        double lambda = 0;
        for (const Vertex v : {apex_f, apex_g}) {
          lambda += 0.5 * distortion[v].along(vertex_normal[v].cross(along));
        }
        const bool concave = (mesh.position(apex_g) - mid).dot(normal[f]) +
                                 (mesh.position(apex_f) - mid).dot(normal[g]) >
                             0;
        curvature[s] = (concave ? 1.0 : options.convex_weight) * sigmoid(1 - lambda);
      });
    }
  }
  errors.rethrow();

  TriangleDistances result;
  result.graph.neighbours.assign(n, kInvalidIndex);
  result.graph.lengths.assign(n, 0);
  std::vector<double> texture_distance(n, 0);
  double sums[3] = {0, 0, 0};
  std::size_t pairs = 0;
  std::vector<Index> slot_of_halfedge(mesh.n_halfedges(), kInvalidIndex);
  for (std::size_t s = 0; s < n; ++s) slot_of_halfedge[slot_halfedge[s].idx()] = Index(s);
  for (std::size_t s = 0; s < n; ++s) {
    const Halfedge o = mesh.opposite(slot_halfedge[s]);
    if (mesh.is_boundary(o)) continue;
    const Index t = slot_of_halfedge[o.idx()];
    result.graph.neighbours[s] = t / 3;
    texture_distance[s] = (side_vector[s] - side_vector[t]).norm();
    sums[0] += geodesic[s], sums[1] += curvature[s], sums[2] += texture_distance[s];
    ++pairs;
  }
  if (pairs == 0) return result;
  if (options.texture_floor > 0) {
    std::vector<double> paired;
    paired.reserve(pairs);
    for (std::size_t s = 0; s < n; ++s) {
      if (result.graph.neighbours[s] != kInvalidIndex) paired.push_back(texture_distance[s]);
    }
    const auto middle = paired.begin() + std::ptrdiff_t(paired.size() / 2);
    std::nth_element(paired.begin(), middle, paired.end());
    const double floor = options.texture_floor * *middle;
    sums[2] = 0;
    for (std::size_t s = 0; s < n; ++s) {
      texture_distance[s] = std::max(0.0, texture_distance[s] - floor);
      if (result.graph.neighbours[s] != kInvalidIndex) sums[2] += texture_distance[s];
    }
  }
  const double c1 = options.geodesic_weight, c2 = options.curvature_weight;
  const double weights[3] = {c1, c2, std::max(0.0, 1 - c1 - c2)};
  double scale[3];
  // A term with (numerically) nothing to measure anywhere adds nothing: its natural scale is 1.
  for (int k = 0; k < 3; ++k) {
    scale[k] = sums[k] > kNegligible * double(pairs) ? weights[k] * double(pairs) / sums[k] : 0;
  }
  result.mean_terms = {sums[0] / double(pairs), sums[1] / double(pairs), sums[2] / double(pairs)};
  for (std::size_t s = 0; s < n; ++s) {
    if (result.graph.neighbours[s] == kInvalidIndex) continue;
    result.graph.lengths[s] =
        scale[0] * geodesic[s] + scale[1] * curvature[s] + scale[2] * texture_distance[s];
  }
  return result;
}

}  // namespace

TextureSamples input_texture_samples(const SurfaceMesh& mesh, const VertexData<Vec6>& points,
                                     const MappingDistortionOptions& options) {
  const VertexData<VertexDistortion> distortion = mapping_distortion(mesh, points, options);
  TextureSamples t;
  t.areas = vertex_areas(mesh).raw();
  t.offsets.push_back(0);
  for (const Vertex v : mesh.vertices()) {
    t.positions.push_back(mesh.position(v));
    t.values.emplace_back(distortion[v].lambda_min, distortion[v].radius_ratio);
    for (const Vertex u : mesh.one_ring(v)) t.neighbours.push_back(u.idx());
    t.offsets.push_back(t.neighbours.size());
  }
  return t;
}

TriangleDistances triangle_distances(const FsMesh& fs, const TriangleDistanceOptions& options) {
  check(options);
  const VertexData<VertexDistortion> distortion = mapping_distortion(fs, options.distortion);
  return adjacent_distances(fs, distortion, face_samples(fs, distortion), true, options);
}

TriangleDistances triangle_distances(const FsMesh& fs, const TextureSamples& samples,
                                     const TriangleDistanceOptions& options) {
  check(options);
  check(samples);
  return adjacent_distances(fs, mapping_distortion(fs, options.distortion), samples, false,
                            options);
}

}  // namespace reliefseg
