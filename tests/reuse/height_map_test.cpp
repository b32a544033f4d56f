#include "reliefseg/reuse/height_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

std::size_t inside(const HeightMap& map) {
  std::size_t n = 0;
  for (float h : map.values) n += !std::isnan(h);
  return n;
}

/// The faces of `mesh` whose corners all pass `keep`, as a mesh of their own.
template <typename Keep>
SurfaceMesh faces_where(const SurfaceMesh& mesh, const Keep& keep) {
  PolygonSoup soup;
  std::vector<Index> kept(mesh.n_vertices(), kInvalidIndex);
  for (Face f : mesh.faces()) {
    const auto corners = mesh.face_vertices(f);
    if (!std::all_of(corners.begin(), corners.end(), keep)) continue;
    for (Vertex v : corners) {
      if (kept[v.idx()] == kInvalidIndex) {
        kept[v.idx()] = Index(soup.points.size());
        soup.points.push_back(mesh.position(v));
      }
      soup.indices.push_back(kept[v.idx()]);
    }
    soup.face_offsets.push_back(soup.indices.size());
  }
  return build_mesh(std::move(soup)).mesh;
}

TEST(HeightMap, APlaneFlattensIsometricallyAndALinearHeightStaysLinear) {
  // A unit square tilted out of z = 0 with heights 1 + x + 2y: the chart is the square turned
  // in its plane, so the heights over the image span exactly their range.
  SurfaceMesh plane = make_plane({.nx = 20, .ny = 20, .jitter = 0.2});
  std::vector<double> heights;
  for (Vertex v : plane.vertices()) {
    const Vec3 p = plane.position(v);
    heights.push_back(1 + p.x() + 2 * p.y());
    plane.position(v) = Vec3(p.x(), 0.6 * p.y(), 0.8 * p.y());
  }
  const HeightMap map = make_height_map(plane, heights, {.pixel = 0.01});
  EXPECT_EQ(map.charts, 1u);
  EXPECT_NEAR(map.distortion.area_p5, 1, 1e-6);
  EXPECT_NEAR(map.distortion.area_p95, 1, 1e-6);
  EXPECT_NEAR(map.distortion.conformal_max, 1, 1e-6);
  // The square's area in pixels, up to its border's half pixels.
  EXPECT_NEAR(double(inside(map)) * 1e-4, 1.0, 0.03);
  float low = 1e9, high = -1e9;
  for (float h : map.values) {
    if (!std::isnan(h)) low = std::min(low, h), high = std::max(high, h);
  }
  EXPECT_NEAR(low, 1, 0.04);
  EXPECT_NEAR(high, 4, 0.04);
  for (Vertex v : plane.vertices()) {  // the chart keeps distances
    ASSERT_NEAR((map.chart[v.idx()] - map.chart[0]).norm(),
                (plane.position(v) - plane.position(Vertex(0))).norm(), 1e-9);
  }
}

TEST(HeightMap, ACylinderFlattensWithoutDistortionAndASphereCapConformally) {
  // A half cylinder is developable: the chart is isometric. A spherical cap is not: its chart
  // stays near-conformal while areas stretch towards the cap's rim.
  const SurfaceMesh cylinder = make_cylinder({.radius = 1, .length = 2, .around = 64, .along = 32});
  const SurfaceMesh piece =
      faces_where(cylinder, [&](Vertex v) { return cylinder.position(v).y() > -1e-9; });
  const HeightMap flat =
      make_height_map(piece, std::vector<double>(piece.n_vertices(), 0.5), {.pixel = 0.02});
  EXPECT_NEAR(flat.distortion.area_p5, 1, 1e-6);
  EXPECT_NEAR(flat.distortion.area_p95, 1, 1e-6);
  EXPECT_LT(flat.distortion.conformal_max, 1 + 1e-6);
  EXPECT_NEAR(double(inside(flat)) * 0.02 * 0.02, surface_area(piece), 0.03 * surface_area(piece));

  const SurfaceMesh sphere = make_sphere(4);
  const SurfaceMesh dome =
      faces_where(sphere, [&](Vertex v) { return sphere.position(v).z() >= 0.5; });
  const HeightMap round = make_height_map(dome, std::vector<double>(dome.n_vertices(), 0));
  EXPECT_LT(round.distortion.conformal_mean, 1.05);
  EXPECT_GT(round.distortion.area_p95 / round.distortion.area_p5, 1.1);
}

TEST(HeightMap, KeepsTheScansLayoutAndSetsOverlappingChartsSideBySide) {
  // Two unit squares 3 apart along x: their charts where they lie, as seen from above. Two
  // squares stacked 0.2 apart along z (a base that turns over itself) would overlap: side by
  // side, four pixels apart.
  const SurfaceMesh square = make_plane({.nx = 8, .ny = 8});
  const auto two = [&](const Vec3& offset) {
    PolygonSoup soup;
    for (const double k : {0.0, 1.0}) {
      const Index first = Index(soup.points.size());
      for (Vertex v : square.vertices()) soup.points.push_back(square.position(v) + k * offset);
      for (Face f : square.faces()) {
        for (Vertex v : square.face_vertices(f)) soup.indices.push_back(first + v.idx());
        soup.face_offsets.push_back(soup.indices.size());
      }
    }
    return build_mesh(std::move(soup)).mesh;
  };
  const SurfaceMesh apart = two(Vec3(3, 0, 0));
  const HeightMap map =
      make_height_map(apart, std::vector<double>(apart.n_vertices(), 1), {.pixel = 0.05});
  EXPECT_EQ(map.charts, 2u);
  for (Vertex v : apart.vertices()) {
    ASSERT_LT((map.chart[v.idx()] - apart.position(v).head<2>()).norm(), 1e-9);
  }
  EXPECT_NEAR(map.width * map.pixel, 4, 3 * map.pixel);  // up to the border pixels
  EXPECT_NEAR(double(inside(map)) * 0.05 * 0.05, 2.0, 0.2);
  const SurfaceMesh stacked = two(Vec3(0, 0, 0.2));
  const HeightMap side =
      make_height_map(stacked, std::vector<double>(stacked.n_vertices(), 1), {.pixel = 0.05});
  EXPECT_NEAR(side.width * side.pixel, 2 + 4 * side.pixel, 3 * side.pixel);
  EXPECT_NEAR(double(inside(side)) * 0.05 * 0.05, 2.0, 0.2);
}

TEST(HeightMap, RefusesBadInput) {
  const SurfaceMesh plane = make_plane({.nx = 4, .ny = 4});
  const std::vector<double> heights(plane.n_vertices(), 0);
  EXPECT_THROW(make_height_map(plane, std::vector<double>(3, 0)), InvalidInput);
  std::vector<double> nan = heights;
  nan[2] = std::nan("");
  EXPECT_THROW(make_height_map(plane, nan), InvalidInput);
  EXPECT_THROW(make_height_map(plane, heights, {.pixel = 1e-6}), InvalidInput);  // 1M pixels a side
}

}  // namespace
}  // namespace reliefseg
