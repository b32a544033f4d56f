#include "reliefseg/reuse/relief_transfer.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "detail/timing.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/editable_mesh.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/kd_tree.h"
#include "reliefseg/core/surface_point.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/reuse/relief_base.h"

namespace reliefseg {

namespace {

using Vec2 = Eigen::Vector2d;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The most pixels the footprint (the relief and its blend) may cover: about as many vertices
/// are added to the target.
constexpr std::size_t kMaxFootprintPixels = 8'000'000;

std::string point_text(const Vec3& p) {
  return fmt::format("({:.4g}, {:.4g}, {:.4g})", p.x(), p.y(), p.z());
}

/// The map padded by the blend's width, its relief's heights extended beyond the outline: each
/// pixel outside takes its nearest relief pixel's height (nearest by a Dijkstra over the pixel
/// grid that carries each pixel's source, within a pixel of the exact distance) times a
/// smoothstep falling from 1 at the outline to 0 at `blend` pixels; 0 farther. Pixel (i, j) of
/// the map is (i + pad, j + pad) here.
HeightMap blended_map(const HeightMap& map, double blend, int& pad) {
  pad = int(std::ceil(blend)) + 1;
  HeightMap out;
  out.width = map.width + 2 * pad, out.height = map.height + 2 * pad;
  out.pixel = map.pixel;
  const std::size_t n = std::size_t(out.width) * std::size_t(out.height);
  out.values.assign(n, 0.0F);
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> source(n);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      const float h = map.values[std::size_t(j) * std::size_t(map.width) + std::size_t(i)];
      if (std::isnan(h)) continue;
      const std::size_t k = std::size_t(j + pad) * std::size_t(out.width) + std::size_t(i + pad);
      out.values[k] = h, distance[k] = 0, source[k] = k;
      queue.emplace(0.0, k);
    }
  }
  const auto column = [&](std::size_t k) { return double(k % std::size_t(out.width)); };
  const auto row = [&](std::size_t k) { return double(k / std::size_t(out.width)); };
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (d > distance[k]) continue;
    const int i = int(column(k)), j = int(row(k));
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int ni = i + di, nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= out.width || nj >= out.height)
          continue;
        const std::size_t m = std::size_t(nj) * std::size_t(out.width) + std::size_t(ni);
        const std::size_t s = source[k];
        const double dm = std::hypot(ni - column(s), nj - row(s));
        if (dm >= distance[m] || dm > blend) continue;
        distance[m] = dm, source[m] = s;
        queue.emplace(dm, m);
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (distance[k] == 0 || !std::isfinite(distance[k])) continue;
    const double t = distance[k] / blend;
    out.values[k] = float(double(out.values[source[k]]) * (1 - t * t * (3 - 2 * t)));
  }
  return out;
}

/// Where the line origin + t direction meets face f (Möller and Trumbore's test): t and the
/// barycentric coordinates of b and c; none for a line in the face's plane or off the face.
struct LineHit {
  double t = 0, u = 0, v = 0;
};
std::optional<LineHit> line_hits_face(const SurfaceMesh& mesh, Face f, const Vec3& origin,
                                      const Vec3& direction) {
  const auto [a, b, c] = mesh.face_vertices(f);
  const Vec3 e1 = mesh.position(b) - mesh.position(a), e2 = mesh.position(c) - mesh.position(a);
  const Vec3 p = direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const Vec3 s = origin - mesh.position(a);
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = s.cross(e1);
  const double v = direction.dot(q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  return LineHit{e2.dot(q) / det, u, v};
}

/// The nearest point where the ray from `origin` along `direction` meets the mesh (every
/// face: a placement is one ray).
std::optional<SurfacePoint> cast_ray(const SurfaceMesh& mesh, const Vec3& origin,
                                     const Vec3& direction) {
  std::optional<SurfacePoint> hit;
  double nearest = std::numeric_limits<double>::infinity();
  for (Face f : mesh.faces()) {
    const std::optional<LineHit> h = line_hits_face(mesh, f, origin, direction);
    if (h && h->t >= 0 && h->t < nearest) {
      nearest = h->t, hit = SurfacePoint{f, Vec3(1 - h->u - h->v, h->u, h->v)};
    }
  }
  return hit;
}

/// +1 where the faces' normals point outwards, -1 for a closed mesh whose faces face inwards
/// (negative enclosed volume).
double outward_side(const SurfaceMesh& mesh) {
  for (Halfedge h : mesh.halfedges()) {
    if (mesh.is_boundary(h)) return 1;
  }
  double volume = 0;
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    volume += mesh.position(a).dot(mesh.position(b).cross(mesh.position(c)));
  }
  return volume < 0 ? -1 : 1;
}

/// The target's faces around the anchor laid flat: the patch of faces within `reach` along the
/// edges, its piece holding the anchor, if it is a disc.
struct Patch {
  BuiltMesh mesh;                ///< input_vertex: the target vertex of each patch vertex
  std::vector<Face> faces;       ///< of the anchor's piece, in patch ids
  std::vector<Vertex> vertices;  ///< of the anchor's piece
  std::vector<Vec2> chart;       ///< per patch vertex (the piece's), model units
  VertexData<double> distance;   ///< per patch vertex, along the edges from the anchor
  Face anchor_face;              ///< in patch ids
};

std::optional<Patch> disc_patch(const SurfaceMesh& target, const SurfacePoint& anchor,
                                const Vec3& anchor_position, double reach) {
  BoundedDijkstra dijkstra(target);
  std::vector<Reached> sources;
  for (Vertex v : target.face_vertices(anchor.face)) {
    sources.push_back({v, (target.position(v) - anchor_position).norm()});
  }
  std::vector<std::uint8_t> inside(target.n_vertices(), 0);
  std::vector<double> distance(target.n_vertices(), kNaN);
  for (const Reached& r : dijkstra.run(sources, reach)) {
    inside[r.vertex.idx()] = 1, distance[r.vertex.idx()] = r.distance;
  }
  Patch patch{.mesh = relief_faces(target, inside)};
  const SurfaceMesh& mesh = patch.mesh.mesh;
  std::vector<Index> patch_vertex(target.n_vertices(), kInvalidIndex);
  for (Vertex v : mesh.vertices()) patch_vertex[patch.mesh.input_vertex[v.idx()]] = v.idx();
  const auto corners = target.face_vertices(anchor.face);
  const Index a = patch_vertex[corners[0].idx()], b = patch_vertex[corners[1].idx()];
  if (a == kInvalidIndex || b == kInvalidIndex) return std::nullopt;
  const Halfedge h = mesh.find_halfedge(Vertex(a), Vertex(b));
  if (!h.is_valid() || !mesh.face(h).is_valid()) return std::nullopt;
  patch.anchor_face = mesh.face(h);
  const Components pieces = connected_components(mesh);
  const Index piece = pieces.face_component[patch.anchor_face];
  // A target vertex the reader split in two within the piece: the patch touches itself there.
  std::vector<std::uint8_t> seen(target.n_vertices(), 0);
  bool copies = false;
  std::size_t vertices = 0, edges = 0, loops = 0;
  for (Vertex v : mesh.vertices()) {
    if (pieces.vertex_component[v] != piece) continue;
    ++vertices;
    std::uint8_t& once = seen[patch.mesh.input_vertex[v.idx()]];
    copies = copies || once;
    once = 1;
  }
  for (Edge e : mesh.edges()) {
    edges += pieces.vertex_component[mesh.to_vertex(mesh.halfedge(e, 0))] == piece;
  }
  for (const auto& loop : boundary_loops(mesh)) {
    loops += pieces.vertex_component[mesh.to_vertex(loop.front())] == piece;
  }
  for (Face f : mesh.faces()) {
    if (pieces.face_component[f] == piece) patch.faces.push_back(f);
  }
  // A disc: Euler characteristic 1 and one border.
  if (copies || loops != 1 || vertices + patch.faces.size() != edges + 1) return std::nullopt;
  patch.chart.assign(mesh.n_vertices(), Vec2::Zero());
  patch.vertices = conformal_flattening(mesh, patch.faces, patch.chart);
  patch.distance = VertexData<double>(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) patch.distance[v] = distance[patch.mesh.input_vertex[v.idx()]];
  return patch;
}

/// The 2D rotation closest to taking the points `from` onto `to` (Kabsch), never a mirror.
Eigen::Matrix2d rotation_between(const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) covariance += from[i] * to[i].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d flip = Eigen::Matrix2d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) flip(1, 1) = -1;
  return svd.matrixV() * flip * svd.matrixU().transpose();
}

/// Twice the signed area of the map triangle q.
double twice_area(const std::array<Vec2, 3>& q) {
  return (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
}

/// Calls visit(i, j) for each pixel (i, j) of a `width` x `height` grid inside `clip` whose
/// centre lies in the map triangle q (to 1e-9 of its barycentric coordinates), until visit
/// returns true; returns whether it did. A degenerate triangle holds no pixel.
template <typename Visit>
bool visit_pixels(const std::array<Vec2, 3>& q, Eigen::AlignedBox2d clip, int width, int height,
                  Visit&& visit) {
  const double det = twice_area(q);
  if (det == 0) return false;
  Eigen::AlignedBox2d box;
  for (const Vec2& p : q) box.extend(p);
  box = box.intersection(clip);
  if (box.isEmpty()) return false;
  const int j1 = std::min(height - 1, int(std::ceil(box.max().y())));
  const int i1 = std::min(width - 1, int(std::ceil(box.max().x())));
  for (int j = std::max(0, int(std::floor(box.min().y() - 0.5))); j <= j1; ++j) {
    for (int i = std::max(0, int(std::floor(box.min().x() - 0.5))); i <= i1; ++i) {
      const Vec2 p(i + 0.5, j + 0.5);
      const double l1 = twice_area({q[0], p, q[2]}) / det, l2 = twice_area({q[0], q[1], p}) / det;
      if (l1 >= -1e-9 && l2 >= -1e-9 && 1 - l1 - l2 >= -1e-9 && visit(i, j)) return true;
    }
  }
  return false;
}

class Transfer {
 public:
  Transfer(const SurfaceMesh& target, const HeightMap& map, const ReliefTransferOptions& options)
      : target_(target), map_(map), options_(options) {}

  ReliefTransfer run() {
    check();
    place_anchor();
    lay_flat();
    check_footprint();
    refine();
    return displace();
  }

 private:
  void check() {
    const auto& o = options_;
    if (!(o.scale > 0) || !std::isfinite(o.scale) || !std::isfinite(o.height_scale) ||
        !std::isfinite(o.rotate) || !(o.blend >= 0) || !std::isfinite(o.blend) ||
        !o.at.allFinite() || !(o.sharp_angle > 0) ||
        (o.direction && !(o.direction->norm() > 0 && o.direction->allFinite()))) {
      throw InvalidInput(
          "transfer: the point and direction must be finite, the scale and sharp angle positive, "
          "the height scale, rotation and blend finite (the blend not negative)");
    }
    if (!(map_.pixel > 0) ||
        map_.values.size() != std::size_t(map_.width) * std::size_t(map_.height)) {
      throw InvalidInput("transfer: the height map's pixel is not positive or its size is wrong");
    }
    if (target_.n_faces() == 0) throw InvalidInput("transfer: the target has no face");
    Vec2 sum = Vec2::Zero();
    std::size_t count = 0;
    for (int j = 0; j < map_.height; ++j) {
      for (int i = 0; i < map_.width; ++i) {
        if (std::isnan(map_.values[std::size_t(j) * std::size_t(map_.width) + std::size_t(i)]))
          continue;
        sum += Vec2(i + 0.5, j + 0.5), ++count;
      }
    }
    if (count == 0) throw InvalidInput("transfer: the height map has no relief pixel");
    centre_ = sum / double(count);
    for (int j = 0; j < map_.height; ++j) {
      for (int i = 0; i < map_.width; ++i) {
        if (std::isnan(map_.values[std::size_t(j) * std::size_t(map_.width) + std::size_t(i)]))
          continue;
        radius_ = std::max(radius_, (Vec2(i + 0.5, j + 0.5) - centre_).norm());
      }
    }
    step_ = options_.scale * map_.pixel;
    const double blend = options_.blend > 0 ? options_.blend / step_ : 4.0;
    radius_ += 1 + blend;
    blended_ = blended_map(map_, blend, pad_);
    std::size_t covered = 0;
    for (int j = 0; j < blended_.height; ++j) {
      for (int i = 0; i < blended_.width; ++i) {
        if (blended_.values[std::size_t(j) * std::size_t(blended_.width) + std::size_t(i)] != 0) {
          support_.extend(Vec2(i, j)).extend(Vec2(i + 1, j + 1));
          ++covered;
        }
      }
    }
    if (covered > kMaxFootprintPixels) {
      throw InvalidInput(fmt::format(
          "transfer: the footprint covers {} pixels of the map, over {}; give a larger pixel "
          "(relief-base --pixel)",
          covered, kMaxFootprintPixels));
    }
  }

  void place_anchor() {
    const double size = bounding_box(target_).diagonal().norm();
    normals_ = vertex_normals(target_);
    double side = outward_side(target_);
    if (options_.direction) {
      const Vec3 d = options_.direction->normalized();
      const std::optional<SurfacePoint> hit = cast_ray(target_, options_.at, d);
      if (!hit) {
        throw InvalidInput(fmt::format("transfer: the ray from {} along {} misses the target",
                                       point_text(options_.at), point_text(d)));
      }
      anchor_ = *hit;
      side = interpolate(target_, normals_, anchor_).dot(d) < 0 ? 1 : -1;
    } else {
      const ClosestPoint nearest = ClosestPointQuery(target_).closest(options_.at);
      if (nearest.distance > 0.05 * size) {
        throw InvalidInput(fmt::format(
            "transfer: the point {} is {:.4g} from the target, farther than 5% of its size {:.4g}",
            point_text(options_.at), nearest.distance, size));
      }
      anchor_ = nearest.point;
    }
    for (Vertex v : target_.vertices()) normals_[v] *= side;
    anchor_position_ = position(target_, anchor_);
    normal_ = interpolate(target_, normals_, anchor_);
    if (!(normal_.norm() > 0)) normal_ = side * face_normal(target_, anchor_.face);
    normal_.normalize();
    mirrored_ = face_normal(target_, anchor_.face).dot(normal_) < 0;
  }

  /// The patch flat, its chart turned into the tangent frame at the anchor, scaled to be
  /// isometric there and carried into the map's pixels.
  void lay_flat() {
    const double footprint = radius_ * step_;
    const double edge = mean_edge_length(target_);
    double longest = 0;  // the anchor's face's corners must be in reach
    for (Vertex v : target_.face_vertices(anchor_.face)) {
      longest = std::max(longest, (target_.position(v) - anchor_position_).norm());
    }
    for (const double reach : {1.5, 1.25, 1.05}) {
      patch_ = disc_patch(target_, anchor_, anchor_position_,
                          std::max(reach * footprint + 2 * edge, 2 * longest));
      if (patch_) break;
    }
    if (!patch_) {
      throw InvalidInput(fmt::format(
          "transfer: the footprint (radius {:.4g}) wraps around the target or covers a hole in it "
          "near {}: the target's patch under it is not a disc",
          footprint, point_text(anchor_position_)));
    }
    const SurfaceMesh& mesh = patch_->mesh.mesh;
    std::vector<Vec2>& chart = patch_->chart;
    if (mirrored_) {
      for (Vertex v : patch_->vertices) chart[v.idx()].y() = -chart[v.idx()].y();
    }
    // The tangent frame: the height map's view axes (relief/height_map.cpp).
    Vec3 x = Vec3::UnitX() - normal_.x() * normal_;
    if (x.norm() < 0.1) x = Vec3::UnitY() - normal_.y() * normal_;
    x.normalize();
    const Vec3 y = normal_.cross(x);
    // The anchor's chart point: its barycentric coordinates are over the target face's corners.
    Vec2 origin = Vec2::Zero();
    const auto corners = target_.face_vertices(anchor_.face);
    for (Vertex p : mesh.face_vertices(patch_->anchor_face)) {
      for (int k = 0; k < 3; ++k) {
        if (patch_->mesh.input_vertex[p.idx()] == corners[k].idx()) {
          origin += anchor_.bary[k] * chart[p.idx()];
        }
      }
    }
    // Rotation and scale from the patch around the anchor: its vertices within half the
    // footprint (at least two edges) and the faces between them.
    const double near = std::max(0.5 * footprint, 2 * edge);
    std::vector<Vec2> from, to;
    std::vector<std::uint8_t> is_near(mesh.n_vertices(), 0);
    for (Vertex v : patch_->vertices) {
      if (patch_->distance[v] > near) continue;
      is_near[v.idx()] = 1;
      const Vec3 d = mesh.position(v) - anchor_position_;
      from.push_back(chart[v.idx()] - origin);
      to.push_back(Vec2(d.dot(x), d.dot(y)));
    }
    const Eigen::Matrix2d turn = rotation_between(from, to);
    double area3 = 0, area2 = 0;
    for (Face f : patch_->faces) {
      const auto [p, q, r] = mesh.face_vertices(f);
      if (!(is_near[p.idx()] || is_near[q.idx()] || is_near[r.idx()])) continue;
      area3 += face_area(mesh, f);
      const Vec2 u = chart[q.idx()] - chart[p.idx()], w = chart[r.idx()] - chart[p.idx()];
      area2 += 0.5 * std::abs(u.x() * w.y() - u.y() * w.x());
    }
    const double scale = area2 > 0 ? std::sqrt(area3 / area2) : 1.0;
    const double angle = -options_.rotate * std::numbers::pi / 180;
    const Eigen::Matrix2d spin = Eigen::Rotation2Dd(angle).toRotationMatrix();
    map_point_.assign(target_.n_vertices(), Vec2::Constant(kNaN));
    for (Vertex v : patch_->vertices) {
      chart[v.idx()] = scale * turn * (chart[v.idx()] - origin);
      const Vec2 r = spin * chart[v.idx()] / step_;
      map_point_[patch_->mesh.input_vertex[v.idx()]] =
          Vec2(centre_.x() + r.x(), centre_.y() - r.y()) + Vec2(pad_, pad_);
    }
    distortion_ = flattening_distortion(mesh, patch_->faces, chart);
  }

  double blended_height(const Vec2& p) const {
    const double h = height_at(blended_, p);
    return std::isnan(h) ? 0 : h;
  }

  /// Whether the blended heights are non-zero somewhere along the map segment a-b.
  bool touches(const Vec2& a, const Vec2& b) const {
    if (!a.allFinite() || !b.allFinite()) return false;
    const int steps = int(std::ceil((b - a).norm())) + 1;
    for (int k = 0; k <= steps; ++k) {
      if (blended_height(a + (b - a) * (double(k) / steps)) != 0) return true;
    }
    return false;
  }

  /// Whether the face of h (in the refined mesh) covers a pixel centre of the blended heights'
  /// support: a face larger than the relief holds it without any of its edges crossing it.
  bool covers(Halfedge h) const {
    const EditableMesh& mesh = *mesh_;
    if (mesh.is_boundary(h)) return false;
    const std::array<Vec2, 3> q = {map_point_[mesh.from_vertex(h).idx()],
                                   map_point_[mesh.to_vertex(h).idx()],
                                   map_point_[mesh.to_vertex(mesh.next(h)).idx()]};
    for (const Vec2& p : q) {
      if (!p.allFinite()) return false;
    }
    return visit_pixels(q, support_, blended_.width, blended_.height, [&](int i, int j) {
      return blended_.values[std::size_t(j) * std::size_t(blended_.width) + std::size_t(i)] != 0;
    });
  }

  /// The relief lies on the patch (its pixels inside the patch's chart) and crosses no sharp
  /// edge.
  void check_footprint() {
    const SurfaceMesh& mesh = patch_->mesh.mesh;
    std::vector<std::uint8_t> covered(blended_.values.size(), 0);
    for (Face f : patch_->faces) {
      const auto corners = mesh.face_vertices(f);
      std::array<Vec2, 3> q;
      for (int k = 0; k < 3; ++k) q[k] = map_point_[patch_->mesh.input_vertex[corners[k].idx()]];
      // The map's y runs down: a triangle counterclockwise seen from outside is clockwise here
      // (its corners run the other way round where the faces face inwards).
      const double det = twice_area(q);
      if (det == 0) continue;  // a degenerate face of the target
      if (mirrored_ ? det < 0 : det > 0) {
        if (touches(q[0], q[1]) || touches(q[1], q[2]) || touches(q[2], q[0])) {
          throw InvalidInput(
              fmt::format("transfer: the target cannot be laid flat under the footprint near {}: "
                          "its flattening folds there",
                          point_text(mesh.position(corners[0]))));
        }
        continue;
      }
      visit_pixels(q, Eigen::AlignedBox2d(Vec2::Zero(), Vec2(blended_.width, blended_.height)),
                   blended_.width, blended_.height, [&](int i, int j) {
                     covered[std::size_t(j) * std::size_t(blended_.width) + std::size_t(i)] = 1;
                     return false;
                   });
    }
    for (int j = 0; j < map_.height; ++j) {
      for (int i = 0; i < map_.width; ++i) {
        if (std::isnan(map_.values[std::size_t(j) * std::size_t(map_.width) + std::size_t(i)]))
          continue;
        if (covered[std::size_t(j + pad_) * std::size_t(blended_.width) + std::size_t(i + pad_)])
          continue;
        left_target(Vec2(i + pad_ + 0.5, j + pad_ + 0.5));
      }
    }
    const double sharp = std::cos(options_.sharp_angle * std::numbers::pi / 180);
    for (Edge e : mesh.edges()) {
      const Halfedge h = mesh.halfedge(e, 0), o = mesh.halfedge(e, 1);
      if (mesh.is_boundary(e)) continue;
      const Vertex a = mesh.from_vertex(h), b = mesh.to_vertex(h);
      const Vec2& pa = map_point_[patch_->mesh.input_vertex[a.idx()]];
      const Vec2& pb = map_point_[patch_->mesh.input_vertex[b.idx()]];
      if (face_normal(mesh, mesh.face(h)).dot(face_normal(mesh, mesh.face(o))) >= sharp ||
          !touches(pa, pb))
        continue;
      const double angle =
          std::acos(std::clamp(face_normal(mesh, mesh.face(h)).dot(face_normal(mesh, mesh.face(o))),
                               -1.0, 1.0)) *
          180 / std::numbers::pi;
      throw InvalidInput(fmt::format(
          "transfer: the footprint folds over a sharp edge of the target ({:.0f} degrees between "
          "its faces, over --sharp-angle {:.0f}) at {}",
          angle, options_.sharp_angle, point_text(0.5 * (mesh.position(a) + mesh.position(b)))));
    }
  }

  /// Says why the relief's pixel p is not on the patch: the target's border is near it, or the
  /// patch ends there (the target turns away within the reach).
  [[noreturn]] void left_target(const Vec2& p) const {
    const SurfaceMesh& mesh = patch_->mesh.mesh;
    Vertex nearest;
    double best = std::numeric_limits<double>::infinity();
    for (Vertex v : patch_->vertices) {
      const double d = (map_point_[patch_->mesh.input_vertex[v.idx()]] - p).norm();
      if (mesh.is_boundary(v) && d < best) best = d, nearest = v;
    }
    const Vertex t(patch_->mesh.input_vertex[nearest.idx()]);
    if (target_.is_boundary(t)) {
      throw InvalidInput(
          fmt::format("transfer: the relief's footprint runs off the target's border near {}",
                      point_text(target_.position(t))));
    }
    throw InvalidInput(
        fmt::format("transfer: the target turns too far under the footprint to lay it flat (its "
                    "patch within 1.5 footprint radii ends near {})",
                    point_text(target_.position(t))));
  }

  /// Splits the target's edges under the footprint, longest first, until none is longer than
  /// 4/3 of a pixel.
  void refine() {
    mesh_.emplace(target_);
    const EditableMesh& mesh = *mesh_;
    const double limit = 4.0 / 3.0 * step_;
    const auto consider = [&](Edge e) {
      const Halfedge h = mesh.halfedge(e, 0);
      const Vertex a = mesh.from_vertex(h), b = mesh.to_vertex(h);
      const double length = (mesh.position(a) - mesh.position(b)).norm();
      if (length > limit && (touches(map_point_[a.idx()], map_point_[b.idx()]) ||
                             covers(mesh.halfedge(e, 0)) || covers(mesh.halfedge(e, 1)))) {
        queue_.emplace(length, e.idx());
      }
    };
    for (Index e = 0; e < Index(mesh.n_edges()); ++e) consider(Edge(e));
    while (!queue_.empty()) {
      const auto [length, index] = queue_.top();
      queue_.pop();
      if (this->length(Edge(index)) != length) continue;  // split since
      bisect(Edge(index), consider);
    }
  }

  double length(Edge e) const {
    const Halfedge h = mesh_->halfedge(e, 0);
    return (mesh_->position(mesh_->from_vertex(h)) - mesh_->position(mesh_->to_vertex(h))).norm();
  }

  /// Splits e at its midpoint after the longest edges of its faces where those are longer
  /// (Rivara's longest-edge propagation path): splitting only the edges under the footprint
  /// would cut the coarse faces beside it into needles.
  template <typename Consider>
  void bisect(Edge e, const Consider& consider) {
    EditableMesh& mesh = *mesh_;
    std::vector<Edge> path{e};
    while (!path.empty()) {
      const Edge top = path.back();
      Edge longer;
      double longest = length(top) * (1 + 1e-12);
      for (int side = 0; side < 2; ++side) {
        const Halfedge h = mesh.halfedge(top, side);
        if (mesh.is_boundary(h)) continue;
        for (const Halfedge g : {mesh.next(h), mesh.next(mesh.next(h))}) {
          const double l = length(mesh.edge(g));
          if (l > longest) longest = l, longer = mesh.edge(g);
        }
      }
      if (longer.is_valid()) {
        path.push_back(longer);
        continue;
      }
      path.pop_back();
      const Halfedge h = mesh.halfedge(top, 0);
      const Vertex a = mesh.from_vertex(h), b = mesh.to_vertex(h);
      const Vertex v = mesh.add_vertex();
      mesh.position(v) = 0.5 * (mesh.position(a) + mesh.position(b));
      map_point_.push_back(0.5 * (map_point_[a.idx()] + map_point_[b.idx()]));
      const Vec3 n = normals_[a] + normals_[b];
      normals_.raw().push_back(n.norm() > 1e-12 ? Vec3(n.normalized()) : normals_[a]);
      mesh.split(top, v);
      for (Halfedge out : mesh.outgoing_halfedges(v)) consider(mesh.edge(out));
    }
  }

  ReliefTransfer displace() {
    EditableMesh& mesh = *mesh_;
    ReliefTransfer out;
    const EditableMesh::Compacted compact = mesh.compact();
    std::vector<Vec3> points(compact.n_vertices);
    out.labels.assign(compact.n_vertices, 0);
    out.map_point.assign(compact.n_vertices, Vec2::Constant(kNaN));
    std::vector<Vec3> before(compact.n_vertices);
    std::vector<double>& heights = out.height;
    heights.assign(compact.n_vertices, 0);
    for (Index v = 0; v < Index(mesh.n_vertices()); ++v) {
      const Index k = compact.new_vertex[v];
      if (k == kInvalidIndex) continue;
      const Vec2& m = map_point_[v];
      before[k] = points[k] = mesh.position(Vertex(v));
      if (!m.allFinite()) continue;
      out.map_point[k] = m - Vec2(pad_, pad_);
      heights[k] = options_.height_scale * blended_height(m);
      points[k] += heights[k] * normals_[Vertex(v)];
      out.labels[k] = heights[k] != 0 || !std::isnan(height_at(map_, out.map_point[k]));
    }
    std::size_t folds = 0;
    Vec3 where = Vec3::Zero();
    for (const auto& t : compact.triangles) {
      if (heights[t[0]] == 0 && heights[t[1]] == 0 && heights[t[2]] == 0) continue;
      const Vec3 n0 = (before[t[1]] - before[t[0]]).cross(before[t[2]] - before[t[0]]);
      const Vec3 n1 = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
      if (n0.squaredNorm() == 0 || n1.dot(n0) > 1e-12 * n0.squaredNorm()) continue;
      if (folds++ == 0) where = before[t[0]];
    }
    if (folds > 0) {
      throw InvalidInput(fmt::format(
          "transfer: {} triangles of the relief turn over on the target (first near {}): its "
          "heights exceed the target's curvature radius there; lower --height-scale or --scale, "
          "or move it",
          folds, point_text(where)));
    }
    check_reach(before, points);
    out.added_vertices = mesh.n_vertices() - target_.n_vertices();
    out.mesh = make_mesh(std::move(points), compact.triangles, "the relief transfer");
    out.anchor = anchor_position_;
    out.normal = normal_;
    out.distortion = distortion_;
    return out;
  }

  /// No vertex's displacement passes through the target: the segment from its place on the
  /// target to its place on the relief crosses no face of the target past its first
  /// thousandth (where it leaves its own faces). Heights that reach another part of the
  /// target (the far wall of a tube narrower than them, a sheet above the footprint) would
  /// make a self-intersecting mesh; the faces' turning over (displace) sees only the heights
  /// against the target's curvature where they stand.
  void check_reach(const std::vector<Vec3>& before, const std::vector<Vec3>& points) const {
    std::vector<Vec3> centres;
    centres.reserve(target_.n_faces());
    double circumradius = 0;  // the largest distance from a face's centroid to its corners
    for (Face f : target_.faces()) {
      const auto [a, b, c] = target_.face_vertices(f);
      const Vec3 centre = (target_.position(a) + target_.position(b) + target_.position(c)) / 3;
      for (Vertex v : {a, b, c}) {
        circumradius = std::max(circumradius, (target_.position(v) - centre).norm());
      }
      centres.push_back(centre);
    }
    const VertexKdTree faces(std::move(centres));
    std::vector<double> crossing(points.size(), kNaN);  // along the way, the first found
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Vec3 along = points[k] - before[k];
      if (!(along.norm() > 0)) continue;
      const Vec3 middle = before[k] + 0.5 * along;
      for (const Neighbour& n : faces.within_radius(middle, 0.5 * along.norm() + circumradius)) {
        const std::optional<LineHit> h =
            line_hits_face(target_, Face(n.vertex.idx()), before[k], along);
        if (h && h->t > 1e-3 && h->t <= 1) {
          crossing[k] = h->t;
          break;
        }
      }
    }
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (std::isnan(crossing[k])) continue;
      const Vec3 along = points[k] - before[k];
      throw InvalidInput(fmt::format(
          "transfer: the relief's heights reach through the target near {} (a height of {:.4g} "
          "crosses it {:.4g} from its foot); lower --height-scale or move the relief",
          point_text(before[k] + crossing[k] * along), along.norm(), crossing[k] * along.norm()));
    }
  }

  const SurfaceMesh& target_;
  const HeightMap& map_;
  const ReliefTransferOptions& options_;
  Vec2 centre_ = Vec2::Zero();  ///< the relief's mean pixel
  double radius_ = 0;           ///< pixels from the centre to the blend's end
  double step_ = 0;             ///< a pixel on the target, model units
  HeightMap blended_;
  int pad_ = 0;
  Eigen::AlignedBox2d support_;  ///< of the blended heights' non-zero pixels
  VertexData<Vec3> normals_;     ///< outward, per target vertex (then per refined one)
  SurfacePoint anchor_;
  Vec3 anchor_position_ = Vec3::Zero(), normal_ = Vec3::Zero();
  bool mirrored_ = false;  ///< the faces' normals point inwards
  std::optional<Patch> patch_;
  std::vector<Vec2> map_point_;  ///< per target (then refined) vertex, in the blended map
  FlatteningDistortion distortion_;
  std::optional<EditableMesh> mesh_;
  std::priority_queue<std::pair<double, Index>> queue_;  ///< edges to split, longest first
};

}  // namespace

ReliefTransfer transfer_relief(const SurfaceMesh& target, const HeightMap& map,
                               const ReliefTransferOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReliefTransfer out = Transfer(target, map, options).run();
  out.seconds = detail::seconds_since(start);
  return out;
}

}  // namespace reliefseg
