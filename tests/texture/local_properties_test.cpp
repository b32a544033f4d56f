#include "reliefseg/texture/local_properties.h"

#include <gtest/gtest.h>

#include <random>

#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

double mean_over(const SurfaceMesh& mesh, const VertexData<double>& values, auto&& keep) {
  double sum = 0;
  int n = 0;
  for (Vertex v : mesh.vertices()) {
    if (!keep(v)) continue;
    sum += values[v];
    ++n;
  }
  return sum / n;
}

void add_normal_noise(SurfaceMesh& mesh, double sigma, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0, sigma);
  const VertexData<Vec3> normals = vertex_normals(mesh);
  for (Vertex v : mesh.vertices()) mesh.position(v) += noise(random) * normals[v];
}

TEST(LocalProperties, PlaneIsFlat) {
  const SurfaceMesh plane = make_plane({.nx = 20, .ny = 20, .jitter = 0.3});
  const LocalProperties p = local_properties(plane);
  for (Vertex v : plane.vertices()) {
    EXPECT_NEAR(p.planarity[v], 0, 1e-12);
    EXPECT_NEAR(p.normal_difference[v], 0, 1e-12);
    EXPECT_NEAR(p.mean_curvature[v], 0, 1e-9);
  }
}

TEST(LocalProperties, SphereHasCurvatureOneOverRadius) {
  const double radius = 2.0;
  const SurfaceMesh sphere = make_sphere(5, radius);
  const LocalProperties p = local_properties(sphere);
  for (Vertex v : sphere.vertices()) {
    EXPECT_NEAR(p.mean_curvature[v], 1 / radius, 0.02 / radius);
    EXPECT_LT(p.planarity[v], 0);  // neighbours lie below the tangent plane
    EXPECT_GT(p.normal_difference[v], 0);
  }
  // With noise of 1% of the edge length the average stays within 5%.
  SurfaceMesh noisy = sphere;
  add_normal_noise(noisy, 0.01 * mean_edge_length(sphere), 5);
  const LocalProperties q = local_properties(noisy);
  EXPECT_NEAR(mean_over(noisy, q.mean_curvature, [](Vertex) { return true; }), 1 / radius,
              0.05 / radius);
}

TEST(LocalProperties, CylinderHasCurvatureOneOverTwiceTheRadius) {
  const double radius = 1.5;
  const SurfaceMesh cylinder =
      make_cylinder({.radius = radius, .length = 3, .around = 120, .along = 60});
  const LocalProperties p = local_properties(cylinder);
  auto interior = [&](Vertex v) { return !cylinder.is_boundary(v); };
  for (Vertex v : cylinder.vertices()) {
    if (interior(v)) {
      EXPECT_NEAR(p.mean_curvature[v], 0.5 / radius, 0.02 / radius);
    }
  }
  SurfaceMesh noisy = cylinder;
  add_normal_noise(noisy, 0.01 * mean_edge_length(cylinder), 9);
  const LocalProperties q = local_properties(noisy);
  EXPECT_NEAR(mean_over(noisy, q.mean_curvature, interior), 0.5 / radius, 0.05 / radius);
}

}  // namespace
}  // namespace reliefseg
