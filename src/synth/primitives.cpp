#include "reliefseg/synth/primitives.h"

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/mesh_builder.h"

namespace reliefseg {

namespace {

using Triangle = std::array<Index, 3>;

/// Two triangles per cell of an (nu x nv)-cell grid of vertices indexed u * (nv + 1) + v,
/// counter-clockwise in (u, v); u wraps around when `wrap_u` (the vertex row nu is row 0).
std::vector<Triangle> grid_triangles(int nu, int nv, bool wrap_u, bool wrap_v,
                                     std::mt19937_64* random_diagonals) {
  const int rows_u = wrap_u ? nu : nu + 1, rows_v = wrap_v ? nv : nv + 1;
  auto id = [&](int u, int v) { return Index((u % rows_u) * rows_v + (v % rows_v)); };
  std::vector<Triangle> triangles;
  triangles.reserve(2 * std::size_t(nu) * std::size_t(nv));
  std::bernoulli_distribution coin(0.5);
  for (int u = 0; u < nu; ++u) {
    for (int v = 0; v < nv; ++v) {
      const Index a = id(u, v), b = id(u + 1, v), c = id(u + 1, v + 1), d = id(u, v + 1);
      if (random_diagonals && coin(*random_diagonals)) {
        triangles.push_back({a, b, d});
        triangles.push_back({b, c, d});
      } else {
        triangles.push_back({a, b, c});
        triangles.push_back({a, c, d});
      }
    }
  }
  return triangles;
}

void require(bool ok, const char* what) {
  if (!ok) throw InvalidInput(what);
}

}  // namespace

SurfaceMesh make_plane(const PlaneOptions& o) {
  require(o.nx >= 1 && o.ny >= 1, "plane: nx and ny must be at least 1");
  require(o.width > 0 && o.height > 0, "plane: width and height must be positive");
  require(o.jitter >= 0 && o.jitter < 0.5, "plane: jitter must be in [0, 0.5)");
  std::mt19937_64 random(o.seed);
  std::uniform_real_distribution<double> offset(-o.jitter, o.jitter);
  const double dx = o.width / o.nx, dy = o.height / o.ny;
  std::vector<Vec3> points;
  for (int i = 0; i <= o.nx; ++i) {
    for (int j = 0; j <= o.ny; ++j) {
      Vec3 p(i * dx, j * dy, 0);
      if (i > 0 && i < o.nx && j > 0 && j < o.ny)
        p += Vec3(offset(random) * dx, offset(random) * dy, 0);
      points.push_back(p);
    }
  }
  return make_mesh(std::move(points), grid_triangles(o.nx, o.ny, false, false, &random));
}

SurfaceMesh make_sphere(int subdivisions, double radius) {
  require(subdivisions >= 0 && subdivisions <= 9, "sphere: subdivisions must be in [0, 9]");
  require(radius > 0, "sphere: radius must be positive");
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                              {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                              {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Triangle> triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                     {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                     {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                     {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3& p : points) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<Index, Index>, Index> midpoints;
    auto midpoint = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = midpoints.try_emplace(key, Index(points.size()));
      if (inserted) points.push_back((points[a] + points[b]).normalized());
      return it->second;
    };
    std::vector<Triangle> finer;
    finer.reserve(4 * triangles.size());
    for (const auto& [a, b, c] : triangles) {
      const Index ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    triangles = std::move(finer);
  }
  for (Vec3& p : points) p *= radius;
  return make_mesh(std::move(points), triangles);
}

SurfaceMesh make_cylinder(const CylinderOptions& o) {
  require(o.radius > 0 && o.length > 0, "cylinder: radius and length must be positive");
  require(o.around >= 3 && o.along >= 1, "cylinder: at least 3 vertices around and 1 cell along");
  std::vector<Vec3> points;
  for (int i = 0; i < o.around; ++i) {
    const double angle = 2 * std::numbers::pi * i / o.around;
    for (int j = 0; j <= o.along; ++j) {
      points.emplace_back(o.radius * std::cos(angle), o.radius * std::sin(angle),
                          o.length * j / o.along);
    }
  }
  return make_mesh(std::move(points), grid_triangles(o.around, o.along, true, false, nullptr));
}

SurfaceMesh make_torus(double major_radius, double minor_radius, int major, int minor) {
  require(major_radius > minor_radius && minor_radius > 0, "torus: need R > r > 0");
  require(major >= 3 && minor >= 3, "torus: at least 3 vertices each way");
  std::vector<Vec3> points;
  for (int i = 0; i < major; ++i) {
    const double u = 2 * std::numbers::pi * i / major;
    for (int j = 0; j < minor; ++j) {
      const double v = 2 * std::numbers::pi * j / minor;
      const double ring = major_radius + minor_radius * std::cos(v);
      points.emplace_back(ring * std::cos(u), ring * std::sin(u), minor_radius * std::sin(v));
    }
  }
  return make_mesh(std::move(points), grid_triangles(major, minor, true, true, nullptr));
}

}  // namespace reliefseg
