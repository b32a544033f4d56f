#include "reliefseg/parts/fs_hierarchy.h"

#include <gtest/gtest.h>

#include "parts_fixtures.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/parts/fs_quality.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

/// Sum over the edges of |x_s - y_s|^2: the spring energy the finer levels relax.
double spring_energy(const FsMesh& m) {
  double e = 0;
  for (Edge edge : m.mesh.edges()) {
    const Halfedge h = m.mesh.halfedge(edge, 0);
    e += (m.points[m.mesh.to_vertex(h)] - m.points[m.mesh.from_vertex(h)]).squaredNorm();
  }
  return e;
}

bool share_a_vertex(const SurfaceMesh& m, Index f, Index g) {
  for (Vertex a : m.face_vertices(Face(f))) {
    for (Vertex b : m.face_vertices(Face(g))) {
      if (a == b) return true;
    }
  }
  return false;
}

class FandiskHierarchy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    input_ = new SurfaceMesh(read_mesh(test::data_dir() / "meshes" / "fandisk.off").mesh);
    coarsest_ = new FsRemeshing(fs_remesh(*input_, {.target_faces = 1500}));
    hierarchy_ = new FsHierarchy(fs_hierarchy(*input_, *coarsest_, {.levels = 2}));
  }
  static void TearDownTestSuite() {
    delete hierarchy_;
    delete coarsest_;
    delete input_;
  }
  static SurfaceMesh* input_;
  static FsRemeshing* coarsest_;
  static FsHierarchy* hierarchy_;
};
SurfaceMesh* FandiskHierarchy::input_ = nullptr;
FsRemeshing* FandiskHierarchy::coarsest_ = nullptr;
FsHierarchy* FandiskHierarchy::hierarchy_ = nullptr;

TEST_F(FandiskHierarchy, EachLevelSplitsEveryTriangleIntoFour) {
  const auto& levels = hierarchy_->levels;
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[0].mesh.mesh.n_faces(), coarsest_->mesh.mesh.n_faces());
  for (std::size_t l = 1; l < levels.size(); ++l) {
    const SurfaceMesh& coarse = levels[l - 1].mesh.mesh;
    const SurfaceMesh& fine = levels[l].mesh.mesh;
    test::expect_valid_connectivity(fine);
    EXPECT_EQ(fine.n_faces(), 4 * coarse.n_faces());
    EXPECT_EQ(fine.n_vertices(), coarse.n_vertices() + coarse.n_edges());
    EXPECT_EQ(test::euler_characteristic(fine), test::euler_characteristic(coarse));
    for (Vertex v : coarse.vertices()) {  // coarse vertices keep their ids and places
      ASSERT_EQ(fine.position(v), coarse.position(v));
    }
    for (Face f : fine.faces()) ASSERT_EQ(levels[l].parent[f.idx()], f.idx() / 4);
    // The first child keeps the parent's first corner; the middle child's corners are all new.
    for (Face f : coarse.faces()) {
      const auto corners = coarse.face_vertices(f);
      const auto child = fine.face_vertices(Face(4 * f.idx()));
      EXPECT_EQ(child[0], corners[0]);
      for (Vertex v : fine.face_vertices(Face(4 * f.idx() + 3))) {
        ASSERT_GE(v.idx(), coarse.n_vertices());
      }
    }
  }
}

TEST_F(FandiskHierarchy, NewVerticesLieOnTheInputAndRelaxTheSprings) {
  const ClosestPointQuery on_input(*input_);
  for (std::size_t l = 1; l < hierarchy_->levels.size(); ++l) {
    const FsMesh& m = hierarchy_->levels[l].mesh;
    for (Vertex v : m.mesh.vertices()) {
      ASSERT_LT(on_input.closest(m.mesh.position(v)).distance, 1e-9);
      ASSERT_LT((position(*input_, m.on_input[v]) - m.mesh.position(v)).norm(), 1e-12);
    }
  }
  const FsHierarchy unrelaxed =
      fs_hierarchy(*input_, *coarsest_, {.levels = 1, .relaxation_sweeps = 0});
  const double before = spring_energy(unrelaxed.levels[1].mesh);
  const double after = spring_energy(hierarchy_->levels[1].mesh);
  EXPECT_LT(after, before);
  const FsMeshQuality q = fs_mesh_quality(*input_, hierarchy_->levels[1].mesh);
  const FsMeshQuality q0 = fs_mesh_quality(*input_, unrelaxed.levels[1].mesh);
  EXPECT_GE(q.quality_r6.p5, q0.quality_r6.p5);
  // Measured 0.75 (0.86 on the coarsest level): midpoints on curved parts are not midpoints
  // in R^6.
  EXPECT_GT(q.quality_r6.p5, 0.7);
  // The coarse vertices stay, so the finer level is as far from the input's creases.
  const FsMeshQuality coarse = fs_mesh_quality(*input_, hierarchy_->levels[0].mesh);
  EXPECT_LT(q.hausdorff, 1.05 * coarse.hausdorff);
}

TEST_F(FandiskHierarchy, MapsThroughTheLevelsAgreeWithDirectProjection) {
  const auto& levels = hierarchy_->levels;
  const FsLevel& finest = levels.back();
  for (std::size_t l = 0; l < levels.size(); ++l) {
    SCOPED_TRACE(l);
    const FsLevel& level = levels[l];
    ASSERT_EQ(level.face_of_input.size(), input_->n_faces());
    ASSERT_EQ(level.input_face.size(), level.mesh.mesh.n_faces());
    // The composition of parent maps from the finest level is this level's map.
    for (std::size_t f = 0; f < input_->n_faces(); ++f) {
      Index g = finest.face_of_input[f];
      for (std::size_t k = levels.size() - 1; k > l; --k) g = levels[k].parent[g];
      ASSERT_EQ(g, level.face_of_input[f]);
    }
    // And it agrees with projecting onto this level directly, up to neighbouring faces.
    const std::vector<Index> direct = closest_faces(*input_, level.mesh.mesh);
    std::size_t same = 0, near = 0;
    for (std::size_t f = 0; f < direct.size(); ++f) {
      same += direct[f] == level.face_of_input[f];
      near += share_a_vertex(level.mesh.mesh, direct[f], level.face_of_input[f]);
    }
    // Measured: 95.2% and 96.8% the same face on levels 0 and 1, every one a neighbour.
    EXPECT_GT(double(same), 0.93 * double(direct.size()));
    EXPECT_GT(double(near), 0.999 * double(direct.size()));
    // Every level face's input face is under it.
    const double edge = fs_mesh_quality(*input_, level.mesh).mean_edge_length;
    for (Face f : level.mesh.mesh.faces()) {
      const Vec3 centre = face_centroid(level.mesh.mesh, f);
      const Vec3 under = face_centroid(*input_, Face(level.input_face[f.idx()]));
      ASSERT_LT((centre - under).norm(), 2 * edge);
    }
  }
}

TEST(FsHierarchy, KeepsBoundaryVerticesOnTheBoundary) {
  const SurfaceMesh input = make_cylinder({.radius = 1, .length = 2, .around = 64, .along = 32});
  const FsRemeshing coarse = fs_remesh(input, {.target_faces = 400});
  const FsHierarchy h = fs_hierarchy(input, coarse, {.levels = 2});
  for (const FsLevel& level : h.levels) {
    const SurfaceMesh& m = level.mesh.mesh;
    EXPECT_EQ(boundary_loops(m).size(), 2u);
    for (Vertex v : m.vertices()) {
      const Vec3& p = m.position(v);
      ASSERT_NEAR(std::hypot(p.x(), p.y()), 1.0, 0.01);
      if (m.is_boundary(v)) {
        ASSERT_TRUE(std::abs(p.z()) < 1e-9 || std::abs(p.z() - 2) < 1e-9);
      }
    }
  }
}

TEST(FsHierarchy, RefusesBadOptions) {
  const SurfaceMesh sphere = make_sphere(2);
  const FsRemeshing coarse = fs_remesh(sphere, {.target_faces = 100});
  EXPECT_THROW(fs_hierarchy(sphere, coarse, {.levels = -1}), InvalidInput);
  EXPECT_THROW(fs_hierarchy(sphere, coarse, {.relaxation_sweeps = -1}), InvalidInput);
  EXPECT_EQ(fs_hierarchy(sphere, coarse, {.levels = 0}).levels.size(), 1u);
  // 100 faces x 4^10 = 105M faces, far beyond 1M for a sphere of a few hundred faces.
  EXPECT_THROW(fs_hierarchy(sphere, coarse, {.levels = 10}), InvalidInput);
  EXPECT_NO_THROW(check_hierarchy_faces(sphere.n_faces(), 62'500, 2));
  EXPECT_THROW(check_hierarchy_faces(sphere.n_faces(), 62'501, 2), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
