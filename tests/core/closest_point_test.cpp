#include "reliefseg/core/closest_point.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

// Brute force over all faces, using the projection when it falls inside and the edges otherwise.
double brute_force_distance(const SurfaceMesh& mesh, const Vec3& p) {
  double best = 1e300;
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    const Vec3 pa = mesh.position(a), pb = mesh.position(b), pc = mesh.position(c);
    const Vec3 bary = barycentric_coordinates(p, pa, pb, pc);
    if (bary.minCoeff() >= 0) {
      best = std::min(best, (bary[0] * pa + bary[1] * pb + bary[2] * pc - p).norm());
    }
    for (auto [s, t] : {std::pair{pa, pb}, std::pair{pb, pc}, std::pair{pc, pa}}) {
      const double x = std::clamp((p - s).dot(t - s) / (t - s).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (s + x * (t - s) - p).norm());
    }
  }
  return best;
}

TEST(ClosestPoint, AgreesWithBruteForceOnAPerturbedSphereAndAPlane) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  for (const SurfaceMesh& mesh : {make_sphere(2), make_plane({.nx = 9, .ny = 7, .jitter = 0.3})}) {
    const ClosestPointQuery query(mesh);
    for (int q = 0; q < 200; ++q) {
      const Vec3 p(coordinate(random), coordinate(random), coordinate(random));
      const ClosestPoint hit = query.closest(p);
      EXPECT_NEAR(hit.distance, brute_force_distance(mesh, p), 1e-12);
      EXPECT_NEAR((position(mesh, hit.point) - hit.position).norm(), 0, 1e-12);
      EXPECT_GE(hit.point.bary.minCoeff(), -1e-15);
      EXPECT_NEAR(hit.point.bary.sum(), 1.0, 1e-12);
    }
  }
}

TEST(ClosestPoint, ATreeBuiltInParallelIsRightAndTheSameOnAnyThreadCount) {
  // 81,920 faces: the subtrees above 32k faces are built as parallel tasks.
  const SurfaceMesh sphere = make_sphere(6);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const ClosestPointQuery serial(sphere);
  omp_set_num_threads(std::max(2, threads));
  const ClosestPointQuery parallel(sphere);
  omp_set_num_threads(threads);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  for (int q = 0; q < 40; ++q) {
    const Vec3 p(coordinate(random), coordinate(random), coordinate(random));
    const ClosestPoint a = serial.closest(p), b = parallel.closest(p);
    EXPECT_NEAR(b.distance, brute_force_distance(sphere, p), 1e-12);
    EXPECT_EQ(a.point.face, b.point.face);
    EXPECT_EQ(a.point.bary, b.point.bary);
  }
}

TEST(ClosestPoint, AHintChangesNothingButTheSearch) {
  const SurfaceMesh mesh = make_sphere(3);
  const ClosestPointQuery query(mesh);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  std::uniform_int_distribution<Index> face(0, Index(mesh.n_faces() - 1));
  for (int q = 0; q < 300; ++q) {
    const Vec3 p(coordinate(random), coordinate(random), coordinate(random));
    const ClosestPoint plain = query.closest(p);
    const ClosestPoint hinted = query.closest(p, Face(face(random)));  // near or not
    EXPECT_NEAR(hinted.distance, plain.distance, 1e-12);
    EXPECT_NEAR((hinted.position - plain.position).norm(), 0, 1e-9);
  }
}

TEST(ClosestPoint, TheLocalSearchFindsTheClosestPointNearTheSurfaceAroundItsStart) {
  // Points stepped along a jittered plane and a sphere, up to 3 edge lengths from the start's
  // centroid and a fifth of one off the surface, as the attraction's samples are: the local
  // search from the start's face agrees with the tree's search.
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto agree = [&](const SurfaceMesh& mesh, bool plane) {
    const ClosestPointQuery query(mesh);
    const double edge = mean_edge_length(mesh);
    std::uniform_int_distribution<Index> face(0, Index(mesh.n_faces() - 1));
    int tested = 0;
    for (int q = 0; q < 300; ++q) {
      const Face start(face(random));
      const Vec3 centre = face_centroid(mesh, start), n = face_normal(mesh, start);
      Vec3 step(unit(random), unit(random), unit(random));
      step -= step.dot(n) * n;
      const Vec3 p =
          centre + 3 * edge * unit(random) * step.normalized() + 0.2 * edge * unit(random) * n;
      // Off the plane's sides the nearest point is on its boundary, not near the start.
      if (plane && (p - Vec3(0.5, 0.5, 0)).head<2>().cwiseAbs().maxCoeff() > 0.45) continue;
      const ClosestPoint near = query.closest_near(p, start), exact = query.closest(p);
      EXPECT_NEAR(near.distance, exact.distance, 1e-12);
      EXPECT_NEAR((near.position - exact.position).norm(), 0, 1e-9);
      ++tested;
    }
    EXPECT_GT(tested, 200);
  };
  agree(make_sphere(4), false);
  agree(make_plane({.nx = 40, .ny = 40, .jitter = 0.3}), true);
  // On a sphere, seen from outside, the distance has one minimum: the search walks there from
  // the far side.
  const SurfaceMesh sphere = make_sphere(3);
  const ClosestPointQuery query(sphere);
  const Vec3 below(0, 0, -2);
  Face top(0);
  for (Face f : sphere.faces()) {
    if (face_centroid(sphere, f).z() > face_centroid(sphere, top).z()) top = f;
  }
  EXPECT_NEAR(query.closest_near(below, top).distance, query.closest(below).distance, 1e-12);
}

TEST(ClosestPoint, ClosestFacesMapsAMeshOntoItselfAndAFinerCopy) {
  const SurfaceMesh coarse = make_sphere(2), fine = make_sphere(3);
  const std::vector<Index> self = closest_faces(coarse, coarse);
  for (Face f : coarse.faces()) EXPECT_EQ(self[f.idx()], f.idx());
  const std::vector<Index> down = closest_faces(fine, coarse);
  ASSERT_EQ(down.size(), fine.n_faces());
  const ClosestPointQuery query(coarse);
  for (Face f : fine.faces()) {
    EXPECT_EQ(down[f.idx()], query.closest(face_centroid(fine, f)).point.face.idx());
  }
}

TEST(ClosestPoint, PointsOnTheSurfaceSnapToThemselves) {
  const SurfaceMesh mesh = make_sphere(3);
  const ClosestPointQuery query(mesh);
  for (Face f : mesh.faces()) {
    const Vec3 p = position(mesh, {f, Vec3(0.25, 0.25, 0.5)});
    const ClosestPoint hit = query.closest(p);
    EXPECT_LT(hit.distance, 1e-12);
    EXPECT_EQ(hit.point.face, f);
  }
}

TEST(MeshBorder, NearestPointOnTheBoundaryEdges) {
  const MeshBorder square(make_plane({.nx = 10, .ny = 10, .jitter = 0.3}));
  ASSERT_FALSE(square.empty());
  EXPECT_LT((square.nearest(Vec3(0.3, 0.1, 0.5)) - Vec3(0.3, 0, 0)).norm(), 1e-12);
  EXPECT_LT((square.nearest(Vec3(1.5, 1.2, 0)) - Vec3(1, 1, 0)).norm(), 1e-12);  // a corner
  EXPECT_TRUE(square.contains(Vec3(1, 0.45, 1e-9), 1e-6));
  EXPECT_FALSE(square.contains(Vec3(0.99, 0.45, 0), 1e-6));
  const MeshBorder sphere(make_sphere(2));
  EXPECT_TRUE(sphere.empty());
  EXPECT_EQ(sphere.nearest(Vec3(1, 2, 3)), Vec3(1, 2, 3));
  EXPECT_FALSE(sphere.contains(Vec3(1, 0, 0), 1));
}

TEST(ClosestPoint, RefusesAMeshWithoutFaces) {
  PolygonSoup soup;
  soup.points = {{0, 0, 0}};
  const BuiltMesh built = build_mesh(soup);
  EXPECT_THROW(ClosestPointQuery{built.mesh}, InvalidInput);
}

}  // namespace
}  // namespace reliefseg
