#pragma once

#include <cstdint>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

struct PlaneOptions {
  int nx = 32;             ///< cells along x
  int ny = 32;             ///< cells along y
  double width = 1.0;      ///< extent along x, from 0
  double height = 1.0;     ///< extent along y, from 0
  double jitter = 0.0;     ///< interior vertices move up to jitter x cell size in x and y
  std::uint64_t seed = 1;  ///< for the jitter
};

/// A triangulated grid in the plane z = 0, normals +z; each cell is split along a diagonal
/// chosen at random (seeded), the usual range-scan triangulation.
SurfaceMesh make_plane(const PlaneOptions& options = {});

/// A geodesic sphere: the icosahedron subdivided `subdivisions` times, projected to the sphere
/// of `radius` about the origin; 10 * 4^s + 2 vertices, outward normals.
SurfaceMesh make_sphere(int subdivisions = 4, double radius = 1.0);

struct CylinderOptions {
  double radius = 1.0;
  double length = 2.0;  ///< along z, from 0
  int around = 64;      ///< vertices around
  int along = 32;       ///< cells along the axis
};

/// An open cylinder about the z axis (two boundary loops), outward normals.
SurfaceMesh make_cylinder(const CylinderOptions& options = {});

/// A torus about the z axis with major radius R and minor radius r, outward normals.
SurfaceMesh make_torus(double major_radius = 1.0, double minor_radius = 0.3, int major = 48,
                       int minor = 24);

}  // namespace reliefseg
