#include "reliefseg/parts/fs_embedding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/mesh_builder.h"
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

TEST(FsEmbedding, QuadricAndPatchNormalsResistNoise) {
  // A plane with noise along z: the quadric fit over the 2-ring averages the noise that the
  // 1-ring normals follow; patches of radius 0.05 (cubes of 6 x 6 cells) average more, and
  // their normal is the plane's within 6 degrees everywhere.
  SurfaceMesh plane = make_plane({.nx = 60, .ny = 60});
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.002);
  for (Vertex v : plane.vertices()) plane.position(v).z() += noise(rng);
  const FsEmbedding one = fs_embedding(plane, {.normals = FsNormals::OneRing});
  const FsEmbedding fit = fs_embedding(plane, {.normals = FsNormals::QuadricFit});
  const FsEmbedding patch =
      fs_embedding(plane, {.normals = FsNormals::Patch, .patch_radius = 0.05});
  EXPECT_EQ(patch.estimate, FsNormals::Patch);
  EXPECT_EQ(patch.patch_radius, 0.05);
  double one_error = 0, fit_error = 0, patch_error = 0;
  for (Vertex v : plane.vertices()) {
    if (plane.is_boundary(v)) continue;
    one_error += std::acos(std::min(1.0, std::abs(one.normals[v].z())));
    fit_error += std::acos(std::min(1.0, std::abs(fit.normals[v].z())));
    patch_error += std::acos(std::min(1.0, patch.normals[v].z()));
    ASSERT_GT(patch.normals[v].z(), std::cos(6 * M_PI / 180));
  }
  EXPECT_LT(fit_error, 0.6 * one_error);
  EXPECT_LT(patch_error, 0.5 * fit_error);
}

TEST(FsEmbedding, PatchNormalsOnASphereAreRadial) {
  // A sphere's normals are radial within their turn over the patch's radius (0.05 rad).
  const SurfaceMesh sphere = make_sphere(5);
  const FsEmbedding round =
      fs_embedding(sphere, {.normals = FsNormals::Patch, .patch_radius = 0.05});
  for (Vertex v : sphere.vertices()) {
    ASSERT_GT(round.normals[v].dot(sphere.position(v).normalized()), std::cos(0.05));
  }
}

TEST(FsEmbedding, PatchNormalsOutvoteAOneRingNormalTurnedOver) {
  // A vertex in 97 moved 1.6 cells along x folds its faces over, and its 1-ring normal points
  // down; a patch's normal follows the faces round it, not the vertex's own estimate.
  SurfaceMesh plane = make_plane({.nx = 60, .ny = 60});
  for (Vertex v : plane.vertices()) {
    if (v.idx() % 97 == 0 && !plane.is_boundary(v)) plane.position(v).x() += 1.6 / 60;
  }
  const FsEmbedding patch =
      fs_embedding(plane, {.normals = FsNormals::Patch, .patch_radius = 0.05});
  const VertexData<Vec3> own = vertex_normals(plane);
  std::size_t turned = 0;
  for (Vertex v : plane.vertices()) {
    turned += own[v].z() < 0;
    ASSERT_GT(patch.normals[v].z(), 0.99) << v.idx();
  }
  EXPECT_GT(turned, 0u);
}

TEST(FsEmbedding, PatchNormalsKeepTheTwoSidesOfAThinWall) {
  // Two noisy sheets 0.01 apart facing away from each other, with patches of radius 0.1: one
  // sum over both sides would leave only their noise.
  const SurfaceMesh sheet = make_plane({.nx = 40, .ny = 40});
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> triangles;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.003);
  for (const double z : {0.0, -0.01}) {
    const Index first = Index(points.size());
    for (Vertex v : sheet.vertices())
      points.push_back(sheet.position(v) + Vec3(0, 0, z + noise(rng)));
    for (Face f : sheet.faces()) {
      const auto [a, b, c] = sheet.face_vertices(f);
      if (z == 0) triangles.push_back({first + a.idx(), first + b.idx(), first + c.idx()});
      if (z != 0) triangles.push_back({first + a.idx(), first + c.idx(), first + b.idx()});
    }
  }
  const SurfaceMesh wall = make_mesh(std::move(points), triangles, "the test");
  const FsEmbedding e = fs_embedding(wall, {.normals = FsNormals::Patch, .patch_radius = 0.1});
  for (Vertex v : wall.vertices()) {
    const double side = v.idx() < sheet.n_vertices() ? 1 : -1;
    ASSERT_GT(side * e.normals[v].z(), 0.99) << v.idx();
  }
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
  EXPECT_THROW(fs_embedding(sphere, {.normals = FsNormals::Patch}), InvalidInput);  // no radius
  EXPECT_THROW(fs_embedding(sphere, {.normals = FsNormals::Patch, .patch_radius = 1e-9}),
               InvalidInput);
}

}  // namespace
}  // namespace reliefseg
