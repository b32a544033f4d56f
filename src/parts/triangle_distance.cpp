#include "reliefseg/parts/triangle_distance.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

namespace {

using TextureVector = Eigen::Vector4d;

/// Below this mean a curvature or texture term (both of order 1 where they measure anything)
/// is rounding noise, and normalising by it would amplify that noise.
constexpr double kNegligible = 1e-9;

/// Eq. 7's vector for one side of an edge: area-weighted statistics of lambda_min and rho (each
/// face's the mean of its corners') over the faces within the sampling radius of one triangle's
/// centroid on its side of the edge, reached from it without crossing the edge. Reused per
/// thread.
class SideSampler {
 public:
  SideSampler(const SurfaceMesh& mesh, const FaceData<Vec3>& centroids,
              const FaceData<Eigen::Vector2d>& values, const FaceData<double>& areas, double radius,
              double deviation_weight)
      : mesh_(mesh),
        centroids_(centroids),
        values_(values),
        areas_(areas),
        radius_(radius),
        deviation_weight_(deviation_weight),
        stamp_of_(mesh.n_faces(), 0) {}

  /// The vector of the side of halfedge h's face.
  TextureVector sample(Halfedge h) {
    ++stamp_;
    const Face start = mesh_.face(h);
    const Vec3 midpoint =
        0.5 * (mesh_.position(mesh_.from_vertex(h)) + mesh_.position(mesh_.to_vertex(h)));
    const Vec3 side = centroids_[start] - midpoint;
    const Face across = mesh_.face(mesh_.opposite(h));
    if (across.is_valid()) stamp_of_[across] = stamp_;  // never step over the edge itself
    queue_.assign({start});
    stamp_of_[start] = stamp_;
    const double r2 = radius_ * radius_;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      for (const Face g : mesh_.face_neighbours(queue_[head])) {
        if (!g.is_valid() || stamp_of_[g] == stamp_) continue;
        stamp_of_[g] = stamp_;
        const Vec3& c = centroids_[g];
        if ((c - midpoint).dot(side) > 0 && (c - centroids_[start]).squaredNorm() <= r2) {
          queue_.push_back(g);
        }
      }
    }
    // Two passes, so that a constant property has exactly zero deviation.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero(), variance = Eigen::Vector2d::Zero();
    double weight = 0;
    for (const Face f : queue_) mean += areas_[f] * values_[f], weight += areas_[f];
    if (!(weight > 0)) return {values_[start].x(), values_[start].y(), 0, 0};
    mean /= weight;
    for (const Face f : queue_) variance += areas_[f] * (values_[f] - mean).cwiseAbs2();
    const Eigen::Vector2d deviation = deviation_weight_ * (variance / weight).cwiseSqrt();
    return {mean.x(), mean.y(), deviation.x(), deviation.y()};
  }

 private:
  const SurfaceMesh& mesh_;
  const FaceData<Vec3>& centroids_;
  const FaceData<Eigen::Vector2d>& values_;
  const FaceData<double>& areas_;
  const double radius_;
  const double deviation_weight_;
  FaceData<unsigned> stamp_of_;
  unsigned stamp_ = 0;
  std::vector<Face> queue_;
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
}

}  // namespace

TriangleDistances triangle_distances(const FsMesh& fs, const TriangleDistanceOptions& options) {
  check(options);
  const SurfaceMesh& mesh = fs.mesh;
  const VertexData<VertexDistortion> distortion = mapping_distortion(fs, options.distortion);
  const VertexData<Vec3> vertex_normal = vertex_normals(mesh);
  const FaceData<Vec3> normal = face_normals(mesh);
  FaceData<Vec3> centroid(mesh.n_faces());
  FaceData<Eigen::Vector2d> value(mesh.n_faces());  // (lambda_min, rho), the corners' mean
  const FaceData<double> area = face_areas(mesh);
  for (const Face f : mesh.faces()) {
    centroid[f] = face_centroid(mesh, f);
    value[f].setZero();
    for (const Vertex v : mesh.face_vertices(f)) {
      value[f] += Eigen::Vector2d(distortion[v].lambda_min, distortion[v].radius_ratio) / 3;
    }
  }
  const double radius =
      options.texture_radius > 0 ? options.texture_radius : 4 * mean_edge_length(mesh);

  const std::size_t n = 3 * mesh.n_faces();
  std::vector<double> geodesic(n, 0), curvature(n, 0);
  std::vector<TextureVector> texture(n);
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
#pragma omp parallel
  {
    SideSampler sampler(mesh, centroid, value, area, radius, options.deviation_weight);
#pragma omp for schedule(static)
    for (std::size_t s = 0; s < n; ++s) {
      const Halfedge h = slot_halfedge[s];
      texture[s] = sampler.sample(h);
      const Halfedge o = mesh.opposite(h);
      if (mesh.is_boundary(o)) continue;
      const Face f = mesh.face(h), g = mesh.face(o);
      const Vec3 a = mesh.position(mesh.from_vertex(h)), b = mesh.position(mesh.to_vertex(h));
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
    }
  }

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
    texture_distance[s] = (texture[s] - texture[t]).norm();
    sums[0] += geodesic[s], sums[1] += curvature[s], sums[2] += texture_distance[s];
    ++pairs;
  }
  if (pairs == 0) return result;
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

}  // namespace reliefseg
