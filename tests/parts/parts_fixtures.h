#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "reliefseg/core/surface_mesh.h"
#include "reliefseg/parts/fs_remeshing.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg::test {

/// A cube [-a-r, a+r]^3 with its edges and corners rounded to radius r: the box [-a, a]^3
/// grown by r. Made by casting the vertices of a geodesic sphere from the centre onto it.
struct RoundedBox {
  double a = 0.4, r = 0.1;

  /// The point of the inner box nearest p.
  Vec3 core(const Vec3& p) const {
    return p.cwiseMax(Vec3::Constant(-a)).cwiseMin(Vec3::Constant(a));
  }
  double signed_distance(const Vec3& p) const { return (p - core(p)).norm() - r; }
  /// Outward unit normal of the surface nearest p (p off the inner box).
  Vec3 normal(const Vec3& p) const { return (p - core(p)).normalized(); }
  /// How many coordinates of p lie beyond the inner box: 1 on a flat side, 2 on an edge
  /// fillet, 3 on a corner.
  int beyond(const Vec3& p) const {
    int n = 0;
    for (int k = 0; k < 3; ++k) n += std::abs(p[k]) > a;
    return n;
  }
  SurfaceMesh mesh(int subdivisions = 6) const {
    SurfaceMesh m = make_sphere(subdivisions, 1.0);
    for (Vertex v : m.vertices()) {
      const Vec3 u = m.position(v).normalized();
      double lo = 0, hi = 2 * (a + r);
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (signed_distance(mid * u) < 0 ? lo : hi) = mid;
      }
      m.position(v) = 0.5 * (lo + hi) * u;
    }
    return m;
  }
};

/// A mesh as its own FS mesh (every vertex on itself), with sensitivity w.
inline FsMesh as_fs_mesh(const SurfaceMesh& mesh, double w = 0.05) {
  FsMesh fs{mesh, VertexData<SurfacePoint>(mesh.n_vertices()), {}};
  fs.points = fs_embedding(mesh, {.sensitivity = w}).points;
  for (Face f : mesh.faces()) {
    const auto corners = mesh.face_vertices(f);
    for (int i = 0; i < 3; ++i) {
      Vec3 b = Vec3::Zero();
      b[i] = 1;
      fs.on_input[corners[i]] = {f, b};
    }
  }
  return fs;
}

}  // namespace reliefseg::test
