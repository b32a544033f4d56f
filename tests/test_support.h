#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/core/surface_mesh.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/synth/relief_scene.h"

namespace reliefseg::test {

/// The shared meshes (../shared/data beside the repository).
inline std::filesystem::path data_dir() {
  return RELIEFSEG_DATA_DIR;
}
/// The folders of ../shared/data that hold meshes (OFF), and how many each holds.
inline std::map<std::string, std::size_t> shared_mesh_folders() {
  return {{"meshes", 6}, {"psb-dev", 19}, {"psb-train", 129}, {"shrec18-dev", 2}};
}

/// V - E + F.
inline long euler_characteristic(const SurfaceMesh& mesh) {
  return long(mesh.n_vertices()) - long(mesh.n_edges()) + long(mesh.n_faces());
}

/// Files committed with the tests (tests/data).
inline std::filesystem::path test_data_dir() {
  return std::filesystem::path(RELIEFSEG_SOURCE_DIR) / "tests" / "data";
}

/// A scene's name as a parameterised test's name, which may not hold '-'.
inline std::string scene_test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

/// `mesh` (same vertex and face ids) and after it `part` moved by `offset`: a second,
/// unconnected part of the scan.
/// Cohen's kappa of per-vertex relief labels against a scene's truth.
inline double scene_kappa(const ReliefScene& scene, std::span<const int> labels) {
  return score_labels(std::vector<int>(scene.labels.begin(), scene.labels.end()), labels).kappa;
}

inline SurfaceMesh with_distant_part(const SurfaceMesh& mesh, const SurfaceMesh& part,
                                     const Vec3& offset) {
  std::vector<Vec3> points = mesh.positions().raw();
  for (Vertex v : part.vertices()) points.push_back(part.position(v) + offset);
  std::vector<std::array<Index, 3>> triangles;
  for (const auto& [m, shift] : {std::pair{&mesh, Index(0)}, {&part, Index(mesh.n_vertices())}}) {
    for (Face f : m->faces()) {
      const auto [a, b, c] = m->face_vertices(f);
      triangles.push_back({a.idx() + shift, b.idx() + shift, c.idx() + shift});
    }
  }
  return make_mesh(std::move(points), triangles, "with_distant_part");
}

/// Asserts the halfedge invariants every mesh must satisfy.
inline void expect_valid_connectivity(const SurfaceMesh& mesh) {
  for (Halfedge h : mesh.halfedges()) {
    ASSERT_EQ(mesh.opposite(mesh.opposite(h)), h);
    ASSERT_EQ(mesh.prev(mesh.next(h)), h) << "halfedge " << h.idx();
    ASSERT_EQ(mesh.next(mesh.prev(h)), h);
    ASSERT_EQ(mesh.from_vertex(mesh.next(h)), mesh.to_vertex(h));
    ASSERT_NE(mesh.to_vertex(h), mesh.from_vertex(h));
    ASSERT_EQ(mesh.face(mesh.next(h)), mesh.face(h));
    ASSERT_FALSE(mesh.is_boundary(h) && mesh.is_boundary(mesh.opposite(h)))
        << "edge " << mesh.edge(h).idx() << " has no face";
    if (!mesh.is_boundary(h)) {
      ASSERT_EQ(mesh.next(mesh.next(mesh.next(h))), h);
    }
  }
  for (Vertex v : mesh.vertices()) {
    if (mesh.is_isolated(v)) continue;
    ASSERT_EQ(mesh.from_vertex(mesh.halfedge(v)), v);
    int boundary = 0;
    for (Halfedge h : mesh.outgoing_halfedges(v)) {
      ASSERT_EQ(mesh.from_vertex(h), v);
      boundary += mesh.is_boundary(h);
    }
    ASSERT_LE(boundary, 1) << "vertex " << v.idx() << " is not manifold";
  }
  for (Face f : mesh.faces()) ASSERT_EQ(mesh.face(mesh.halfedge(f)), f);
}

}  // namespace reliefseg::test
