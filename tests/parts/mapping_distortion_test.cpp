#include "reliefseg/parts/mapping_distortion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "parts_fixtures.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

// Models are scaled to a unit box, so a radius R in a box of side 2R becomes 1/2.
double expected_lambda(double w, double scaled_radius) {
  return 1 / std::sqrt(1 + w * w / (scaled_radius * scaled_radius));
}

TEST(MappingDistortion, FlatOnAPlane) {
  const SurfaceMesh plane = make_plane({.nx = 12, .ny = 12, .jitter = 0.2});
  const VertexData<VertexDistortion> d = mapping_distortion(test::as_fs_mesh(plane, 0.5));
  for (Vertex v : plane.vertices()) {
    EXPECT_NEAR(d[v].lambda_min, 1, 1e-9);
    EXPECT_NEAR(d[v].lambda_max, 1, 1e-9);
    EXPECT_NEAR(d[v].radius_ratio, 1, 1e-9);
  }
}

TEST(MappingDistortion, CylinderDistortsAroundButNotAlong) {
  // Radius 1, length 4: the box's longest side is 4, the scaled radius 1/4.
  const SurfaceMesh cylinder = make_cylinder({.radius = 1, .length = 4, .around = 64, .along = 64});
  const double w = 0.25;
  const VertexData<VertexDistortion> d = mapping_distortion(test::as_fs_mesh(cylinder, w));
  const double lambda = expected_lambda(w, 0.25);  // 1 / sqrt(2)
  int checked = 0;
  for (Vertex v : cylinder.vertices()) {
    const Vec3& p = cylinder.position(v);
    if (p.z() < 0.5 || p.z() > 3.5) continue;  // the disk must not reach the rims
    EXPECT_NEAR(d[v].lambda_min, lambda, 0.02 * lambda);
    EXPECT_NEAR(d[v].lambda_max, 1, 0.02);
    EXPECT_LT(std::abs(d[v].d_min.z()), 0.2) << "d_min runs around the axis";
    EXPECT_GT(std::abs(d[v].d_max.z()), 0.98) << "d_max runs along it";
    EXPECT_NEAR(d[v].along(d[v].d_min), d[v].lambda_min, 1e-12);
    EXPECT_NEAR(d[v].along(d[v].d_max), d[v].lambda_max, 1e-12);
    const Vec3 diagonal = (d[v].d_min + d[v].d_max).normalized();
    EXPECT_NEAR(d[v].along(diagonal), std::hypot(d[v].lambda_min, d[v].lambda_max) / std::sqrt(2),
                1e-12);
    // rho = sqrt(area ratio) = sqrt(lambda_min lambda_max) for a linear map.
    EXPECT_NEAR(d[v].radius_ratio, std::sqrt(lambda), 0.03);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(MappingDistortion, SphereDistortsEveryDirectionAlike) {
  const SurfaceMesh sphere = make_sphere(4, 1.0);  // box side 2: scaled radius 1/2
  for (const double w : {0.1, 0.5}) {
    const VertexData<VertexDistortion> d = mapping_distortion(test::as_fs_mesh(sphere, w));
    const double lambda = expected_lambda(w, 0.5);
    for (Vertex v : sphere.vertices()) {
      EXPECT_NEAR(d[v].lambda_min, lambda, 0.03 * lambda) << "w " << w;
      EXPECT_NEAR(d[v].lambda_max, lambda, 0.03 * lambda) << "w " << w;
      EXPECT_NEAR(d[v].radius_ratio, lambda, 0.03 * lambda) << "w " << w;
    }
  }
}

TEST(MappingDistortion, RefusesAnEmptyDisk) {
  const SurfaceMesh plane = make_plane({.nx = 2, .ny = 2});
  EXPECT_THROW(mapping_distortion(test::as_fs_mesh(plane), {.rings = 0}), InvalidInput);
  EXPECT_THROW(mapping_distortion(plane, VertexData<Vec6>(plane.n_vertices() - 1)), InvalidInput)
      << "a point missing";
}

}  // namespace
}  // namespace reliefseg
