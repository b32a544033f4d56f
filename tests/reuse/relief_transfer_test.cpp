#include "reliefseg/reuse/relief_transfer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/reuse/relief_base.h"
#include "reliefseg/synth/primitives.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {
namespace {

/// The bird of bird-dimples at 20k vertices as relief-base makes its height map (true labels
/// and period).
struct Bird {
  ReliefScene scene;
  double period = 0;
  HeightMap map;
};

const Bird& bird() {
  static const Bird b = [] {
    const SceneSpec& spec = find_scene("bird-dimples");
    Bird out{.scene = make_scene(spec, {.vertices = 20000}), .period = spec.texture_period};
    const ReliefBase base =
        estimate_relief_base(out.scene.mesh, out.scene.labels, {.texture_period = out.period});
    const BuiltMesh relief = relief_faces(out.scene.mesh, out.scene.labels);
    const BaseUnder under = base_under(relief.mesh, ClosestPointQuery(out.scene.mesh), base);
    out.map = make_height_map(under.base, under.height);
    return out;
  }();
  return b;
}

/// The faces of `mesh` whose normal turned against `outward` at their centroid, or whose area
/// is not positive.
std::size_t bad_faces(const SurfaceMesh& mesh, const std::function<Vec3(const Vec3&)>& outward) {
  std::size_t bad = 0;
  for (Face f : mesh.faces()) {
    bad += !(face_area(mesh, f) > 1e-12) ||
           face_normal(mesh, f).dot(outward(face_centroid(mesh, f))) <= 0;
  }
  return bad;
}

TEST(ReliefTransfer, OnAPlaneTheHeightsAreTheMapsAndTheFootprintTurnsAndScales) {
  const Bird& b = bird();
  const SurfaceMesh plane = make_plane({.nx = 40, .ny = 40, .width = 200, .height = 200});
  const ReliefTransfer t = transfer_relief(plane, b.map, {.at = Vec3(100, 100, 5)});
  EXPECT_EQ(t.anchor, Vec3(100, 100, 0));
  EXPECT_NEAR(t.normal.z(), 1, 1e-12);
  EXPECT_GT(t.added_vertices, 5000u);
  EXPECT_NEAR(t.distortion.conformal_max, 1, 1e-6);
  // Every vertex stands at its height over the plane z = 0 (normal +z); inside the outline,
  // away from it by a pixel, that is the map's height at its point.
  double worst = 0, worst_map = 0;
  Eigen::AlignedBox3d box;
  for (Vertex v : t.mesh.vertices()) {
    worst = std::max(worst, std::abs(t.mesh.position(v).z() - t.height[v.idx()]));
    const Eigen::Vector2d& p = t.map_point[v.idx()];
    if (std::isnan(height_at(b.map, p))) continue;
    box.extend(t.mesh.position(v));
    bool interior = true;  // the four pixels it interpolates are the relief's
    for (int dj = 0; dj < 2; ++dj) {
      for (int di = 0; di < 2; ++di) {
        const int i = int(std::floor(p.x() - 0.5)) + di, j = int(std::floor(p.y() - 0.5)) + dj;
        interior = interior && i >= 0 && j >= 0 && i < b.map.width && j < b.map.height &&
                   !std::isnan(b.map.values[std::size_t(j * b.map.width + i)]);
      }
    }
    if (interior) {
      worst_map = std::max(worst_map, std::abs(t.height[v.idx()] - height_at(b.map, p)));
    }
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_map, 1e-5);
  EXPECT_EQ(bad_faces(t.mesh, [](const Vec3&) { return Vec3::UnitZ(); }), 0u);
  // The map's x is the model's x: the bird is wider than tall, as in the scene.
  const double width = b.map.width * b.map.pixel, height = b.map.height * b.map.pixel;
  EXPECT_NEAR(box.sizes().x(), width, 0.1 * width);
  EXPECT_NEAR(box.sizes().y(), height, 0.1 * height);
  // Turned a quarter counterclockwise the bird's width lies along y; at scale 1.5 it covers
  // 2.25 times the vertices (the refinement follows the map's pixel, scaled).
  const ReliefTransfer turned =
      transfer_relief(plane, b.map, {.at = Vec3(100, 100, 0), .rotate = 90});
  Eigen::AlignedBox3d turned_box;
  for (Vertex v : turned.mesh.vertices()) {
    if (!std::isnan(height_at(b.map, turned.map_point[v.idx()]))) {
      turned_box.extend(turned.mesh.position(v));
    }
  }
  EXPECT_NEAR(turned_box.sizes().y(), width, 0.1 * width);
  EXPECT_NEAR(turned_box.sizes().x(), height, 0.1 * height);
  // At scale 1.5 the footprint is 1.5 times as wide, its edges at most 4/3 of the scaled pixel,
  // the heights halved.
  const ReliefTransfer scaled =
      transfer_relief(plane, b.map, {.at = Vec3(100, 100, 0), .scale = 1.5, .height_scale = 0.5});
  Eigen::AlignedBox3d scaled_box;
  double top = 0, scaled_top = 0, longest = 0;
  for (Vertex v : scaled.mesh.vertices()) {
    if (!std::isnan(height_at(b.map, scaled.map_point[v.idx()]))) {
      scaled_box.extend(scaled.mesh.position(v));
    }
    scaled_top = std::max(scaled_top, scaled.mesh.position(v).z());
  }
  for (Vertex v : t.mesh.vertices()) top = std::max(top, t.mesh.position(v).z());
  for (Edge e : scaled.mesh.edges()) {
    const Halfedge h = scaled.mesh.halfedge(e, 0);
    const Vertex u = scaled.mesh.from_vertex(h), w = scaled.mesh.to_vertex(h);
    if (std::isnan(height_at(b.map, scaled.map_point[u.idx()])) ||
        std::isnan(height_at(b.map, scaled.map_point[w.idx()])))
      continue;
    Vec3 d = scaled.mesh.position(u) - scaled.mesh.position(w);
    d.z() = 0;  // the edge on the plane, before the displacement
    longest = std::max(longest, d.norm());
  }
  EXPECT_NEAR(scaled_box.sizes().x(), 1.5 * box.sizes().x(), 0.05 * box.sizes().x());
  EXPECT_NEAR(scaled_box.sizes().y(), 1.5 * box.sizes().y(), 0.05 * box.sizes().y());
  EXPECT_LE(longest, 4.0 / 3.0 * 1.5 * b.map.pixel + 1e-9);
  EXPECT_NEAR(scaled_top, 0.5 * top, 0.02 * top);
}

TEST(ReliefTransfer, AFaceLargerThanTheReliefIsRefinedUnderIt) {
  // A plane of two triangles (a CAD model's): no edge crosses the relief, its faces cover it.
  const Bird& b = bird();
  const SurfaceMesh square = make_plane({.nx = 1, .ny = 1, .width = 200, .height = 200});
  const ReliefTransfer t = transfer_relief(square, b.map, {.at = Vec3(100, 100, 0)});
  EXPECT_GT(t.added_vertices, 5000u);
  double top = 0;
  for (float h : b.map.values) top = std::isnan(h) ? top : std::max(top, double(h));
  double highest = 0;
  for (Vertex v : t.mesh.vertices()) highest = std::max(highest, t.mesh.position(v).z());
  EXPECT_NEAR(highest, top, 0.05 * top);
  EXPECT_EQ(bad_faces(t.mesh, [](const Vec3&) { return Vec3::UnitZ(); }), 0u);
}

TEST(ReliefTransfer, RoundTripOntoACylinderKeepsTheHeights) {
  // The round trip: the bird (its scene a plane) onto cylinders, then relief-base's
  // fit on the result against the heights the transfer gave. Measured 2026-12-24, RMS in h:
  // targets with edges near the map's pixel (nothing refined) 0.12% at radius 80, 0.49% at 40;
  // coarser targets, refined under the footprint, 0.25% (radius 80, edges of 1.6 pixels) and
  // 0.71% (radius 40, 3 pixels). Issue 31 asks 3%.
  const Bird& b = bird();
  for (const auto& [radius, edge] : {std::pair{80.0, 0.9}, {40.0, 0.9}, {80.0, 1.6}, {40.0, 3.0}}) {
    const double e = edge * b.map.pixel;
    const SurfaceMesh cylinder =
        make_cylinder({.radius = radius,
                       .length = 100,
                       .around = int(std::round(2 * std::numbers::pi * radius / e)),
                       .along = int(std::round(100 / e))});
    const ReliefTransfer t = transfer_relief(cylinder, b.map, {.at = Vec3(radius + 5, 0, 50)});
    EXPECT_NEAR((t.anchor - Vec3(radius, 0, 50)).norm(), 0, 1e-9);
    EXPECT_NEAR(t.distortion.conformal_mean, 1, 1e-3);
    const auto radial = [](const Vec3& p) { return Vec3(p.x(), p.y(), 0); };
    EXPECT_EQ(bad_faces(t.mesh, radial), 0u);
    const ReliefBase base = estimate_relief_base(t.mesh, t.labels, {.texture_period = b.period});
    double sum = 0;
    std::size_t count = 0;
    for (Vertex v : t.mesh.vertices()) {
      if (!t.labels[v.idx()]) continue;
      sum += std::pow(base.height[v] - t.height[v.idx()], 2);
      ++count;
    }
    const double rms = std::sqrt(sum / double(count)) / b.scene.relief_height;
    EXPECT_EQ(t.added_vertices == 0, edge < 4.0 / 3.0) << radius << " " << edge;
    EXPECT_LT(rms, 0.015) << radius << " " << edge;
    // The map's y runs along the axis: the bird stands upright on the cylinder.
    Eigen::AlignedBox3d box;
    for (Vertex v : t.mesh.vertices()) {
      if (!std::isnan(height_at(b.map, t.map_point[v.idx()]))) box.extend(t.mesh.position(v));
    }
    EXPECT_NEAR(box.sizes().z(), b.map.height * b.map.pixel, 0.1 * b.map.height * b.map.pixel);
  }
}

TEST(ReliefTransfer, TheReliefStandsOutwardsWhateverTheFacesOrientation) {
  const Bird& b = bird();
  const SurfaceMesh sphere = make_sphere(5, 80);
  const auto outward = [](const Vec3& p) { return p; };
  for (const SurfaceMesh& mesh : {sphere, reverse_orientation(sphere)}) {
    const ReliefTransfer t = transfer_relief(mesh, b.map, {.at = Vec3(0, 0, 90)});
    EXPECT_GT(t.normal.z(), 0.999);
    double top = 0;
    for (Vertex v : t.mesh.vertices()) top = std::max(top, t.mesh.position(v).norm());
    EXPECT_NEAR(top, 80 + 2.4, 0.4);
    EXPECT_GT(t.distortion.conformal_mean, 1);  // a sphere does not flatten isometrically
    EXPECT_LT(t.distortion.conformal_mean, 1.01);
    if (&mesh == &sphere) {
      EXPECT_EQ(bad_faces(t.mesh, outward), 0u);
    }
  }
  // Placed from a view: the ray from below meets the sphere's bottom, and the relief faces it.
  const ReliefTransfer below =
      transfer_relief(sphere, b.map, {.at = Vec3(0, 0, -200), .direction = Vec3(0, 0, 1)});
  EXPECT_NEAR((below.anchor - Vec3(0, 0, -80)).norm(), 0, 0.2);
  EXPECT_LT(below.normal.z(), -0.999);
}

/// The message of transfer_relief's InvalidInput, empty when it does not throw.
std::string refusal(const SurfaceMesh& target, const ReliefTransferOptions& options) {
  try {
    transfer_relief(target, bird().map, options);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return {};
}

TEST(ReliefTransfer, RefusesPlacementsItCannotMake) {
  const SurfaceMesh plane = make_plane({.nx = 40, .ny = 40, .width = 200, .height = 200});
  EXPECT_NE(refusal(plane, {.at = Vec3(20, 100, 0)}).find("runs off the target's border"),
            std::string::npos);
  EXPECT_NE(refusal(plane, {.at = Vec3(100, 100, 50)}).find("farther than 5%"), std::string::npos);
  EXPECT_NE(refusal(plane, {.at = Vec3(100, 100, 5), .direction = Vec3(0, 0, 1)}).find("misses"),
            std::string::npos);
  EXPECT_NE(refusal(plane, {.at = Vec3(100, 100, 0), .scale = 0}).find("positive"),
            std::string::npos);
  // A thin tube: the footprint would wrap around it.
  const SurfaceMesh tube = make_cylinder({.radius = 8, .length = 200, .around = 64, .along = 100});
  EXPECT_NE(refusal(tube, {.at = Vec3(8, 0, 100)}).find("wraps around"), std::string::npos);
  // A plane folded at x = 100 by 90 degrees: the footprint crosses the crease.
  SurfaceMesh folded = plane;
  for (Vertex v : folded.vertices()) {
    Vec3& p = folded.position(v);
    if (p.x() > 100) p = Vec3(100, p.y(), -(p.x() - 100));
  }
  EXPECT_NE(refusal(folded, {.at = Vec3(90, 100, 0)}).find("sharp edge"), std::string::npos);
  EXPECT_EQ(refusal(folded, {.at = Vec3(90, 100, 0), .sharp_angle = 95}), "");
  // Inside a bowl (the lower half of a sphere, its faces turned inwards), heights beyond its
  // radius turn triangles over.
  const SurfaceMesh sphere = make_sphere(5, 20);
  std::vector<std::uint8_t> lower(sphere.n_vertices());
  for (Vertex v : sphere.vertices()) lower[v.idx()] = sphere.position(v).z() < 1;
  const SurfaceMesh bowl = reverse_orientation(relief_faces(sphere, lower).mesh);
  EXPECT_EQ(refusal(bowl, {.at = Vec3(0, 0, -20), .scale = 0.15}), "");
  EXPECT_NE(
      refusal(bowl, {.at = Vec3(0, 0, -20), .scale = 0.15, .height_scale = 12}).find("turn over"),
      std::string::npos);
  // A second sheet over the plane, 1 mm above it: the bird's heights (up to 2.6 mm) reach
  // through it, a third of them (0.87 mm) do not; 10 mm above, nothing does.
  const auto sheets = [&](double gap) {
    std::vector<Vec3> points;
    std::vector<std::array<Index, 3>> triangles;
    for (const double z : {0.0, gap}) {
      const Index first = Index(points.size());
      for (Vertex v : plane.vertices()) points.push_back(plane.position(v) + Vec3(0, 0, z));
      for (Face f : plane.faces()) {
        const auto [a, b, c] = plane.face_vertices(f);
        triangles.push_back({first + a.idx(), first + b.idx(), first + c.idx()});
      }
    }
    return make_mesh(std::move(points), triangles, "two sheets");
  };
  EXPECT_NE(refusal(sheets(1), {.at = Vec3(100, 100, 0)}).find("reach through the target"),
            std::string::npos);
  EXPECT_EQ(refusal(sheets(1), {.at = Vec3(100, 100, 0), .height_scale = 1.0 / 3}), "");
  EXPECT_EQ(refusal(sheets(10), {.at = Vec3(100, 100, 0)}), "");
}

}  // namespace
}  // namespace reliefseg
