#include "reliefseg/parts/fs_embedding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

TEST(FsEmbedding, SphereEdgeLengthsAreAnalytic) {
  // On a sphere of radius R the normal is x / R, so an edge of length l has R^6 length
  // l * sqrt(s^2 + w^2 / R^2) up to the vertex normals' discretisation.
  const double radius = 2.0, w = 0.08;
  const SurfaceMesh sphere = make_sphere(4, radius);
  const FsEmbedding e = fs_embedding(sphere, {.sensitivity = w});
  const double s = 1.0 / (2 * radius);
  EXPECT_NEAR(e.scale, s, 1e-3);
  const EdgeData<double> lengths = fs_edge_lengths(sphere, e);
  const EdgeData<double> euclidean = edge_lengths(sphere);
  for (Edge edge : sphere.edges()) {
    const double expected = euclidean[edge] * std::sqrt(s * s + w * w / (radius * radius));
    ASSERT_NEAR(lengths[edge], expected, 5e-3 * expected) << "edge " << edge.idx();
  }
  for (Vertex v : sphere.vertices()) {
    ASSERT_NEAR(e.normals[v].dot(sphere.position(v).normalized()), 1.0, 1e-4);
    ASSERT_GE(e.points[v].head<3>().minCoeff(), -1e-12);
    ASSERT_LE(e.points[v].head<3>().maxCoeff(), 1 + 1e-12);
  }
}

TEST(FsEmbedding, SurfacePointInterpolatesTheCorners) {
  const SurfaceMesh sphere = make_sphere(2);
  const FsEmbedding e = fs_embedding(sphere);
  const Face f(7);
  const auto [a, b, c] = sphere.face_vertices(f);
  const Vec6 p = e.point(sphere, {f, Vec3(0.2, 0.3, 0.5)});
  EXPECT_LT((p - (0.2 * e.points[a] + 0.3 * e.points[b] + 0.5 * e.points[c])).norm(), 1e-12);
  EXPECT_LT((e.point(sphere.position(a), e.normals[a]) - e.points[a]).norm(), 1e-12);
}

TEST(FsEmbedding, QuadricNormalsResistNoise) {
  // A plane with noise along z: the quadric fit over the 2-ring averages the noise that the
  // 1-ring normals follow.
  SurfaceMesh plane = make_plane({.nx = 60, .ny = 60});
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.002);
  for (Vertex v : plane.vertices()) plane.position(v).z() += noise(rng);
  const FsEmbedding one = fs_embedding(plane, {.normals = FsNormals::OneRing});
  const FsEmbedding fit = fs_embedding(plane, {.normals = FsNormals::QuadricFit});
  double one_error = 0, fit_error = 0;
  for (Vertex v : plane.vertices()) {
    if (plane.is_boundary(v)) continue;
    one_error += std::acos(std::min(1.0, std::abs(one.normals[v].z())));
    fit_error += std::acos(std::min(1.0, std::abs(fit.normals[v].z())));
  }
  EXPECT_LT(fit_error, 0.6 * one_error);
}

TEST(FsEmbedding, TriangleAreaInR6) {
  Vec6 a = Vec6::Zero(), b = Vec6::Zero(), c = Vec6::Zero();
  b[0] = 2;
  c[4] = 3;  // the second edge along a normal axis
  EXPECT_NEAR(triangle_area(a, b, c), 3.0, 1e-12);
  EXPECT_NEAR(triangle_area(a, b, b), 0.0, 1e-12);
}

TEST(FsEmbedding, RefusesBadInput) {
  EXPECT_THROW(fs_embedding(SurfaceMesh()), InvalidInput);
  const SurfaceMesh sphere = make_sphere(1);
  EXPECT_THROW(fs_embedding(sphere, {.sensitivity = -0.1}), InvalidInput);
  EXPECT_THROW(fs_embedding(sphere, {.sensitivity = std::nan("")}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
