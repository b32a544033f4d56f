#pragma once

#include <array>
#include <optional>
#include <span>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// The three local surface properties of paper 000 §4.1.1, in the column order of its Table 2.
enum class LocalProperty { Planarity = 0, MeanCurvature = 1, NormalDifference = 2 };
inline constexpr int kLocalPropertyCount = 3;

/// Per-vertex local surface properties on the 1-ring (paper 000 §4.1.1). Normals are
/// angle-weighted averages of the face normals (Thürmer & Wüthrich; the paper follows [50]).
struct LocalProperties {
  VertexData<Vec3> normals;
  VertexData<double> planarity;          ///< eq. 1: n . mean(v' - v); negative on convex bumps
  VertexData<double> mean_curvature;     ///< paraboloid fit, 1/length; +1/R on a sphere of radius R
  VertexData<double> normal_difference;  ///< eq. 2: 1 - mean(n' . n), in [0, 2]

  const VertexData<double>& operator[](LocalProperty p) const;
};

/// The properties of every vertex from its 1-ring; those not in `which` are left at 0 (the
/// normals are always computed). Isolated vertices get 0.
LocalProperties local_properties(const SurfaceMesh& mesh,
                                 std::array<bool, kLocalPropertyCount> which = {true, true, true});

/// Planarity (eq. 1) of v over the given neighbours (v itself may be among them).
double planarity(const SurfaceMesh& mesh, const VertexData<Vec3>& normals, Vertex v,
                 std::span<const Vertex> neighbours);
/// Normal difference (eq. 2) of v over the given neighbours.
double normal_difference(const VertexData<Vec3>& normals, Vertex v,
                         std::span<const Vertex> neighbours);
/// The height field z = a x^2 + b xy + c y^2 + d x + e y over the tangent frame (t1, t2) of the
/// normal at a vertex, in model units.
struct Paraboloid {
  Vec3 t1, t2;
  double a = 0, b = 0, c = 0, d = 0, e = 0;
};
/// Least-squares paraboloid through v fitted to the neighbours in the frame of the normal at v
/// (Meek & Walton's fit, the paper's [35]); with fewer than 6 neighbours the linear terms are
/// dropped (0); none with fewer than 4 (a boundary vertex of two faces: no over-determined fit)
/// or a zero normal.
std::optional<Paraboloid> fit_paraboloid(const SurfaceMesh& mesh, const VertexData<Vec3>& normals,
                                         Vertex v, std::span<const Vertex> neighbours);
/// Mean curvature at v of its fit_paraboloid; 0 where there is none.
double mean_curvature(const SurfaceMesh& mesh, const VertexData<Vec3>& normals, Vertex v,
                      std::span<const Vertex> neighbours);

}  // namespace reliefseg
