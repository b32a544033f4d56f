#include "reliefseg/relief/mesh_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reliefseg/core/errors.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

double mean_radius(const SurfaceMesh& mesh) {
  double sum = 0;
  for (Vertex v : mesh.vertices()) sum += mesh.position(v).norm();
  return sum / double(mesh.n_vertices());
}

/// The largest |z| over the interior, away from the boundary by `margin`.
double interior_amplitude(const SurfaceMesh& mesh, double margin) {
  double amplitude = 0;
  for (Vertex v : mesh.vertices()) {
    const Vec3& p = mesh.position(v);
    if (p.x() < margin || p.x() > 1 - margin || p.y() < margin || p.y() > 1 - margin) continue;
    amplitude = std::max(amplitude, std::abs(p.z()));
  }
  return amplitude;
}

TEST(MeshSmoothing, KeepsTheTopologyAndAFlatPlaneFlat) {
  const SurfaceMesh plane = make_plane({.nx = 30, .ny = 30, .jitter = 0.3});
  for (SmoothingScheme scheme : {SmoothingScheme::Laplacian, SmoothingScheme::Taubin}) {
    const SurfaceMesh smoothed = smooth_mesh(plane, {.scheme = scheme, .iterations = 10});
    ASSERT_EQ(smoothed.n_vertices(), plane.n_vertices());
    ASSERT_EQ(smoothed.n_faces(), plane.n_faces());
    for (Face f : plane.faces()) ASSERT_EQ(smoothed.face_vertices(f), plane.face_vertices(f));
    test::expect_valid_connectivity(smoothed);
    for (Vertex v : smoothed.vertices()) {
      const Vec3& p = smoothed.position(v);
      EXPECT_NEAR(p.z(), 0, 1e-12);
      // The boundary is smoothed along itself: its sides stay straight away from the corners
      // (which round off); Laplacian steps are convex combinations, so stay in the square.
      if (scheme == SmoothingScheme::Laplacian) {
        EXPECT_GE(std::min(p.x(), p.y()), -1e-12);
        EXPECT_LE(std::max(p.x(), p.y()), 1 + 1e-12);
      }
      if (plane.is_boundary(v)) {
        const Vec3& q = plane.position(v);
        const bool vertical_side = q.x() == 0 || q.x() == 1;
        const double along = vertical_side ? q.y() : q.x();
        if (along < 0.35 || along > 0.65) continue;
        EXPECT_NEAR(vertical_side ? p.x() : p.y(), vertical_side ? q.x() : q.y(), 1e-4) << v.idx();
      }
    }
  }
}

TEST(MeshSmoothing, RemovesFineRipplesAndKeepsBroadShapes) {
  // z = a sin(2 pi x / L) on a grid of spacing 1/60: a ripple of 4 cells and a bump of 60.
  const auto amplitude_after = [](double wavelength, int iterations) {
    SurfaceMesh mesh = make_plane({.nx = 60, .ny = 60, .jitter = 0.2});
    for (Vertex v : mesh.vertices()) {
      Vec3& p = mesh.position(v);
      p.z() = 0.01 * std::sin(2 * std::numbers::pi * p.x() / wavelength) *
              std::sin(std::numbers::pi * p.y());
    }
    return interior_amplitude(smooth_mesh(mesh, {.iterations = iterations}), 0.2) / 0.01;
  };
  EXPECT_LT(amplitude_after(4.0 / 60, 10), 0.05);
  EXPECT_GT(amplitude_after(2.0, 10), 0.8);
}

TEST(MeshSmoothing, TaubinShrinksASphereFarLessThanLaplacian) {
  const SurfaceMesh sphere = make_sphere(3);
  const double laplacian = 1 - mean_radius(smooth_mesh(sphere, {.iterations = 10}));
  const double taubin =
      1 - mean_radius(smooth_mesh(sphere, {.scheme = SmoothingScheme::Taubin, .iterations = 10}));
  EXPECT_GT(laplacian, 0.05);                    // measured 0.107 of the radius
  EXPECT_LT(std::abs(taubin), 0.1 * laplacian);  // measured -0.003 (a slight inflation)
  // Zero iterations: the mesh as it is.
  const SurfaceMesh same = smooth_mesh(sphere, {.iterations = 0});
  for (Vertex v : sphere.vertices()) EXPECT_EQ(same.position(v), sphere.position(v));
}

TEST(MeshSmoothing, DefaultIterationsFollowTheTextureScaleAndRefuseBadInput) {
  EXPECT_EQ(default_smoothing_iterations(8, 1), 5);
  EXPECT_EQ(default_smoothing_iterations(12, 1), 12);
  EXPECT_EQ(default_smoothing_iterations(1, 1), 5);
  EXPECT_EQ(default_smoothing_iterations(100, 1), 40);
  EXPECT_THROW(default_smoothing_iterations(0, 1), InvalidInput);
  EXPECT_THROW(smooth_mesh(make_sphere(1), {.iterations = -1}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
