#include "reliefseg/core/heat_geodesics.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "geodesics_fixtures.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

// Errors relative to the distance scale `scale` (the largest exact distance), over vertices at
// least `skip` away from the source.
test::RelativeError errors(const SurfaceMesh& mesh, const VertexData<double>& d,
                           const std::function<double(Vertex)>& exact, double skip) {
  test::RelativeError e;
  std::size_t n = 0;
  for (Vertex v : mesh.vertices()) {
    const double x = exact(v);
    if (x < skip) continue;
    const double error = std::abs(d[v] - x) / x;
    e.mean += error;
    e.max = std::max(e.max, error);
    ++n;
  }
  e.mean /= double(n);
  return e;
}

TEST(HeatGeodesics, PlaneDistancesAreEuclidean) {
  const SurfaceMesh plane = make_plane({.nx = 64, .ny = 64, .jitter = 0.3});
  const HeatGeodesicSolver solver(plane);
  const Vertex source(32 * 65 + 32);
  const VertexData<double> d = solver.distances(std::array{source});
  EXPECT_EQ(d[source], 0);
  const Vec3 o = plane.position(source);
  const auto e = errors(
      plane, d, [&](Vertex v) { return (plane.position(v) - o).norm(); }, 0.1);
  RecordProperty("plane_errors", fmt::format("mean {:.4f} max {:.4f}", e.mean, e.max));
  EXPECT_LT(e.mean, 0.02);
  EXPECT_LT(e.max, 0.08);
}

TEST(HeatGeodesics, SphereDistancesAreGreatCircles) {
  const double radius = 1.5;
  const SurfaceMesh sphere = make_sphere(5, radius);
  const HeatGeodesicSolver solver(sphere);
  const Vertex source(0);
  const VertexData<double> d = solver.distances(std::array{source});
  const Vec3 o = sphere.position(source);
  const auto e = errors(
      sphere, d, [&](Vertex v) { return test::sphere_distance(o, sphere.position(v), radius); },
      0.1 * radius);
  RecordProperty("sphere_errors", fmt::format("mean {:.4f} max {:.4f}", e.mean, e.max));
  EXPECT_LT(e.mean, 0.02);
  EXPECT_LT(e.max, 0.08);
}

TEST(HeatGeodesics, CylinderDistancesAreTheUnrolledPlane) {
  const double radius = 1.0;
  const SurfaceMesh cylinder =
      make_cylinder({.radius = radius, .length = 4, .around = 96, .along = 64});
  const HeatGeodesicSolver solver(cylinder);
  const Vertex source(32);  // on the middle ring
  const VertexData<double> d = solver.distances(std::array{source});
  const Vec3 o = cylinder.position(source);
  const auto e = errors(
      cylinder, d,
      [&](Vertex v) { return test::cylinder_distance(o, cylinder.position(v), radius); }, 0.2);
  RecordProperty("cylinder_errors", fmt::format("mean {:.4f} max {:.4f}", e.mean, e.max));
  EXPECT_LT(e.mean, 0.02);
  EXPECT_LT(e.max, 0.08);
}

TEST(HeatGeodesics, ScaledEdgeLengthsScaleTheDistances) {
  const SurfaceMesh sphere = make_sphere(3);
  EdgeData<double> lengths = edge_lengths(sphere);
  const VertexData<double> base =
      HeatGeodesicSolver(sphere, lengths).distances(std::array{Vertex(4)});
  for (double& l : lengths.raw()) l *= 3;
  const VertexData<double> scaled =
      HeatGeodesicSolver(sphere, lengths).distances(std::array{Vertex(4)});
  for (Vertex v : sphere.vertices()) EXPECT_NEAR(scaled[v], 3 * base[v], 1e-6 * (1 + base[v]));
}

TEST(HeatGeodesics, TheFactorisationServesManySources) {
  const SurfaceMesh sphere = make_sphere(4);
  const HeatGeodesicSolver solver(sphere);
  for (Vertex s : {Vertex(0), Vertex(100), Vertex(1000)}) {
    const VertexData<double> d = solver.distances(std::array{s});
    const Vec3 o = sphere.position(s);
    const auto e = errors(
        sphere, d, [&](Vertex v) { return test::sphere_distance(o, sphere.position(v), 1.0); },
        0.1);
    EXPECT_LT(e.mean, 0.03);
  }
  // Two antipodal sources: no vertex is farther than a quarter great circle.
  const VertexData<double> two = solver.distances(std::array{Vertex(0), Vertex(3)});
  for (double x : two.raw()) EXPECT_LT(x, 0.5 * std::numbers::pi * 1.05);
}

TEST(HeatGeodesics, ComponentsWithoutSourcesAreUnreachable) {
  PolygonSoup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  soup.add_face(std::array<Index, 3>{0, 1, 2});
  soup.add_face(std::array<Index, 3>{3, 4, 5});
  const SurfaceMesh mesh = build_mesh(soup).mesh;
  const VertexData<double> d = HeatGeodesicSolver(mesh).distances(std::array{Vertex(0)});
  EXPECT_EQ(d[Vertex(0)], 0);
  EXPECT_TRUE(std::isfinite(d[Vertex(1)]));
  EXPECT_TRUE(std::isinf(d[Vertex(4)]));
}

TEST(HeatGeodesics, RefusesBadInput) {
  const SurfaceMesh sphere = make_sphere(1);
  const HeatGeodesicSolver solver(sphere);
  EXPECT_THROW(solver.distances({}), InvalidInput);
  EXPECT_THROW(solver.distances(std::array{Vertex(1000)}), InvalidInput);
  EXPECT_THROW(HeatGeodesicSolver(sphere, EdgeData<double>(2, 1.0)), InvalidInput);
  EXPECT_THROW(HeatGeodesicSolver(sphere, {.time_factor = 0}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
