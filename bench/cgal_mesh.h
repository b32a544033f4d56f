// reliefseg meshes as CGAL Surface_mesh, for the benchmark programs that run CGAL beside
// reliefseg (built only where Debian's libcgal-dev is installed; never part of the library).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg::bench {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

/// The same vertices and faces, in the same order.
inline CgalMesh to_cgal(const SurfaceMesh& mesh) {
  CgalMesh out;
  std::vector<CgalMesh::Vertex_index> ids;
  for (Vertex v : mesh.vertices()) {
    const Vec3& p = mesh.position(v);
    ids.push_back(out.add_vertex({p.x(), p.y(), p.z()}));
  }
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    out.add_face(ids[a.idx()], ids[b.idx()], ids[c.idx()]);
  }
  return out;
}

}  // namespace reliefseg::bench
