#include "reliefseg/parts/triangle_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "parts_fixtures.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

/// D_geod of the pair (f, slot): centroid - shared edge midpoint - centroid.
double geodesic(const SurfaceMesh& m, Face f, int slot) {
  Halfedge h = m.halfedge(f);
  for (int i = 0; i < slot; ++i) h = m.next(h);
  const Vec3 mid = 0.5 * (m.position(m.from_vertex(h)) + m.position(m.to_vertex(h)));
  return (face_centroid(m, f) - mid).norm() +
         (face_centroid(m, m.face(m.opposite(h))) - mid).norm();
}

void expect_symmetric(const FaceGraph& g) {
  for (std::size_t s = 0; s < g.neighbours.size(); ++s) {
    const Index n = g.neighbours[s];
    if (n == kInvalidIndex) continue;
    int back = 0;
    for (int j = 0; j < 3; ++j) {
      if (g.neighbours[3 * n + j] == s / 3) {
        EXPECT_NEAR(g.lengths[3 * n + j], g.lengths[s], 1e-12);
        ++back;
      }
    }
    EXPECT_EQ(back, 1);
  }
}

TEST(TriangleDistance, OnAPlaneOnlyTheGeodesicTermIsLeft) {
  const SurfaceMesh plane = make_plane({.nx = 10, .ny = 10, .jitter = 0.3});
  const TriangleDistances d = triangle_distances(test::as_fs_mesh(plane));
  EXPECT_EQ(d.graph.n_faces(), plane.n_faces());
  EXPECT_EQ(d.mean_terms.curvature, 0);
  EXPECT_NEAR(d.mean_terms.texture, 0, 1e-12);
  expect_symmetric(d.graph);
  for (Face f : plane.faces()) {
    const auto neighbours = plane.face_neighbours(f);
    for (int i = 0; i < 3; ++i) {
      const Index n = d.graph.neighbours[3 * f.idx() + i];
      ASSERT_EQ(n == kInvalidIndex, !neighbours[i].is_valid());
      if (n == kInvalidIndex) continue;
      EXPECT_EQ(n, neighbours[i].idx());
      EXPECT_NEAR(d.graph.lengths[3 * f.idx() + i],
                  0.15 * geodesic(plane, f, i) / d.mean_terms.geodesic, 1e-9);
    }
  }
}

/// A plane with a 45 degree ramp up from x = 0.4 to x = 0.6: a concave crease at its foot, a
/// convex one at its top.
SurfaceMesh ramp() {
  SurfaceMesh m = make_plane({.nx = 50, .ny = 20});
  for (Vertex v : m.vertices()) {
    Vec3& p = m.position(v);
    p.z() = std::clamp(p.x() - 0.4, 0.0, 0.2);
  }
  return m;
}

TEST(TriangleDistance, ConcaveCreasesCostOneOverEtaTimesConvexOnes) {
  const SurfaceMesh m = ramp();
  TriangleDistanceOptions options;
  options.geodesic_weight = 0;
  options.curvature_weight = 1;
  const TriangleDistances d = triangle_distances(test::as_fs_mesh(m), options);
  expect_symmetric(d.graph);
  double foot = 0, top = 0, flat = 0;
  for (Face f : m.faces()) {
    const double x = face_centroid(m, f).x();
    for (int i = 0; i < 3; ++i) {
      const double l = d.graph.lengths[3 * f.idx() + i];
      if (std::abs(x - 0.4) < 0.02) foot = std::max(foot, l);
      if (std::abs(x - 0.6) < 0.02) top = std::max(top, l);
      if (x < 0.3 || x > 0.7) flat = std::max(flat, l);
    }
  }
  EXPECT_GT(foot, 0);
  EXPECT_NEAR(top / foot, options.convex_weight, 1e-6) << "G saturates on both creases";
  EXPECT_EQ(flat, 0) << "two rings away from a crease the surface is flat";
}

/// Bumps of period 0.05 on x > 0.5 of the plane [0, 1] x [0, 0.5], flat elsewhere.
SurfaceMesh half_bumpy_plane() {
  SurfaceMesh m = make_plane({.nx = 80, .ny = 40, .height = 0.5});
  for (Vertex v : m.vertices()) {
    Vec3& p = m.position(v);
    if (p.x() > 0.5) {
      p.z() = 0.004 * std::sin(2 * std::numbers::pi * p.x() / 0.05) *
              std::sin(2 * std::numbers::pi * p.y() / 0.05);
    }
  }
  return m;
}

/// Pair lengths away from the plane's border: the mean at the patch's edge, the largest deep
/// in the flat part, the mean deep in the bumps.
struct PatchEdge {
  double near = 0, far_flat = 0, far_textured = 0;
};
PatchEdge patch_edge(const SurfaceMesh& m, const TriangleDistances& d) {
  PatchEdge e;
  int n_near = 0, n_textured = 0;
  for (Face f : m.faces()) {
    const Vec3 c = face_centroid(m, f);
    if (c.y() < 0.1 || c.y() > 0.4) continue;
    for (int i = 0; i < 3; ++i) {
      const double l = d.graph.lengths[3 * f.idx() + i];
      if (std::abs(c.x() - 0.5) < 0.02) e.near += l, ++n_near;
      if (c.x() < 0.4) e.far_flat = std::max(e.far_flat, l);
      if (c.x() > 0.6 && c.x() < 0.9) e.far_textured += l, ++n_textured;
    }
  }
  e.near /= n_near, e.far_textured /= n_textured;
  return e;
}

TriangleDistanceOptions texture_only() {
  TriangleDistanceOptions options;
  options.geodesic_weight = 0;
  options.curvature_weight = 0;
  options.texture_radius = 0.05;
  return options;
}

TEST(TriangleDistance, TextureTermMarksTheEdgeOfATexturedPatch) {
  const SurfaceMesh m = half_bumpy_plane();
  const PatchEdge e = patch_edge(m, triangle_distances(test::as_fs_mesh(m), texture_only()));
  EXPECT_NEAR(e.far_flat, 0, 1e-9) << "flat on both sides: same statistics";
  EXPECT_GT(e.near, 3 * e.far_textured);
}

TEST(TriangleDistance, TextureTermSamplesTheGivenSurface) {
  // A coarse flat FS mesh (20 x 10 cells, no texture of its own) over the bumpy plane: with
  // the bumpy plane's vertices as samples, the patch's edge shows.
  const FsMesh coarse = test::as_fs_mesh(make_plane({.nx = 20, .ny = 10, .height = 0.5}));
  EXPECT_NEAR(triangle_distances(coarse, texture_only()).mean_terms.texture, 0, 1e-12);
  const SurfaceMesh fine = half_bumpy_plane();
  const TextureSamples samples = input_texture_samples(fine, fs_embedding(fine).points);
  EXPECT_EQ(samples.size(), fine.n_vertices());
  const TriangleDistances d = triangle_distances(coarse, samples, texture_only());
  const PatchEdge e = patch_edge(coarse.mesh, d);
  EXPECT_NEAR(e.far_flat, 0, 1e-9);
  EXPECT_GT(e.near, 3 * e.far_textured);
}

TEST(TriangleDistance, DifferencesUnderTheTextureFloorCountAsNone) {
  const SurfaceMesh m = half_bumpy_plane();
  const FsMesh fs = test::as_fs_mesh(m);
  TriangleDistanceOptions options = texture_only();
  const TriangleDistances plain = triangle_distances(fs, options);
  options.texture_floor = 1;
  const TriangleDistances floored = triangle_distances(fs, options);
  // max(0, D - floor) rescaled: zero at or below the median, the order of the rest kept.
  std::vector<std::size_t> paired;
  for (std::size_t s = 0; s < floored.graph.lengths.size(); ++s) {
    if (floored.graph.neighbours[s] != kInvalidIndex) paired.push_back(s);
  }
  std::sort(paired.begin(), paired.end(), [&](std::size_t a, std::size_t b) {
    return plain.graph.lengths[a] < plain.graph.lengths[b];
  });
  const std::size_t pairs = paired.size();
  std::size_t zero = 0;
  for (std::size_t i = 0; i < pairs; ++i) {
    zero += floored.graph.lengths[paired[i]] == 0;
    if (i > 0) {
      EXPECT_GE(floored.graph.lengths[paired[i]], floored.graph.lengths[paired[i - 1]] - 1e-12);
    }
  }
  EXPECT_GE(zero, pairs / 2) << "the pairs at or below the median";
  expect_symmetric(floored.graph);
  const PatchEdge e = patch_edge(m, floored);
  EXPECT_GT(e.near, 10 * e.far_textured) << "the noise inside the bumps is gone, the edge stays";
  const PatchEdge before = patch_edge(m, plain);
  EXPECT_GT(e.near / e.far_textured, before.near / before.far_textured);
}

TEST(TriangleDistance, RefusesBadWeights) {
  const FsMesh fs = test::as_fs_mesh(make_plane({.nx = 3, .ny = 3}));
  TriangleDistanceOptions o;
  o.geodesic_weight = 0.5, o.curvature_weight = 0.6;
  EXPECT_THROW(triangle_distances(fs, o), InvalidInput);
  o = {}, o.geodesic_weight = -0.1;
  EXPECT_THROW(triangle_distances(fs, o), InvalidInput);
  o = {}, o.convex_weight = 0;
  EXPECT_THROW(triangle_distances(fs, o), InvalidInput);
  o = {}, o.sigmoid_threshold = 0;
  EXPECT_THROW(triangle_distances(fs, o), InvalidInput);
  o = {}, o.texture_radius = -1;
  EXPECT_THROW(triangle_distances(fs, o), InvalidInput);
  o = {}, o.texture_floor = -1;
  EXPECT_THROW(triangle_distances(fs, o), InvalidInput);
  TextureSamples samples = input_texture_samples(fs.mesh, fs.points);
  samples.neighbours.front() = Index(samples.size());
  EXPECT_THROW(triangle_distances(fs, samples), InvalidInput) << "a neighbour out of range";
  EXPECT_THROW(triangle_distances(fs, TextureSamples{}), InvalidInput) << "no samples";
}

}  // namespace
}  // namespace reliefseg
