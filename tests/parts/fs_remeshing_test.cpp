#include "reliefseg/parts/fs_remeshing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "parts_fixtures.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/parts/fs_hierarchy.h"
#include "reliefseg/parts/fs_quality.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

using test::RoundedBox;

double degrees(double radians) {
  return radians * 180 / std::numbers::pi;
}

double angle(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

/// Mean over the faces on the box's edge fillets of (extent along the fillet's axis) /
/// (extent across it), and how many such faces there are.
std::pair<double, std::size_t> fillet_elongation(const RoundedBox& box, const SurfaceMesh& m) {
  double sum = 0;
  std::size_t n = 0;
  for (Face f : m.faces()) {
    const Vec3 c = face_centroid(m, f);
    if (box.beyond(c) != 2) continue;
    int axis = 0;
    while (std::abs(c[axis]) > box.a) ++axis;
    double along = 0, across = 0;
    const auto corners = m.face_vertices(f);
    for (Vertex u : corners) {
      for (Vertex v : corners) {
        Vec3 d = m.position(u) - m.position(v);
        along = std::max(along, std::abs(d[axis]));
        d[axis] = 0;
        across = std::max(across, d.norm());
      }
    }
    sum += along / across;
    ++n;
  }
  return {n ? sum / double(n) : 0.0, n};
}

/// Area-weighted mean angle (degrees) between the faces' normals and the true normals.
double normal_error(const RoundedBox& box, const SurfaceMesh& m) {
  double sum = 0, area = 0;
  for (Face f : m.faces()) {
    const double a = face_area(m, f);
    sum += a * degrees(angle(face_normal(m, f), box.normal(face_centroid(m, f))));
    area += a;
  }
  return sum / area;
}

TEST(FsRemeshing, RoundedBoxFilletsGetThinTrianglesAlongThem) {
  // Across a fillet of radius rho (unit-box units) the normal turns at 1 / rho, so R^6
  // stretches it by sqrt(1 + (w / rho)^2) and equilateral R^6 triangles are that much longer
  // along it than across.
  const RoundedBox box;
  const SurfaceMesh input = box.mesh(6);
  const double rho = box.r / (2 * (box.a + box.r));
  double last_error = 1e9;
  std::size_t last_count = 0;
  for (double w : {0.0, 0.1, 0.2}) {
    SCOPED_TRACE(w);
    const FsRemeshing r = fs_remesh(input, {.target_faces = 3000, .embedding = {.sensitivity = w}});
    const auto [elongation, on_fillets] = fillet_elongation(box, r.mesh.mesh);
    const double expected = std::sqrt(1 + std::pow(w / rho, 2));
    // Measured: 0.99, 1.37, 2.00 against 1, 1.41, 2.24.
    EXPECT_NEAR(elongation, expected, 0.15 * expected);
    // More faces on the fillets, and the rounded edges followed more closely.
    EXPECT_GT(on_fillets, last_count);
    const double error = normal_error(box, r.mesh.mesh);
    EXPECT_LT(error, 0.9 * last_error);
    last_error = error;
    last_count = on_fillets;
    const FsMeshQuality q = fs_mesh_quality(input, r.mesh);
    EXPECT_GT(q.quality_r6.mean, 0.9);
    EXPECT_GT(q.quality_r6.p5, 0.75);
    EXPECT_LT(q.hausdorff, 0.25 * q.mean_edge_length);
  }
}

/// For the input's sharp edges (dihedral angle over 40 degrees), the mean absolute difference
/// (degrees) between the input's angle and the remeshed one, each measured between the
/// normals of the faces `offset` either side of the edge's midpoint.
double crease_angle_error(const SurfaceMesh& input, const SurfaceMesh& remeshed, double offset) {
  const ClosestPointQuery on_input(input), on_remeshed(remeshed);
  double sum = 0;
  std::size_t n = 0;
  for (Edge e : input.edges()) {
    if (input.is_boundary(e)) continue;
    const Halfedge h = input.halfedge(e, 0);
    const Face f1 = input.face(h), f2 = input.face(input.opposite(h));
    const Vec3 n1 = face_normal(input, f1), n2 = face_normal(input, f2);
    if (degrees(angle(n1, n2)) < 40) continue;
    const Vec3 a = input.position(input.from_vertex(h)), b = input.position(input.to_vertex(h));
    const Vec3 m = 0.5 * (a + b), t = (b - a).normalized();
    const Vec3 d1 = n1.cross(t), d2 = t.cross(n2);  // into f1 and f2, in their planes
    const Vec3 p1 = m + offset * d1, p2 = m + offset * d2;
    const double truth = angle(face_normal(input, on_input.closest(p1).point.face),
                               face_normal(input, on_input.closest(p2).point.face));
    const double got = angle(face_normal(remeshed, on_remeshed.closest(p1).point.face),
                             face_normal(remeshed, on_remeshed.closest(p2).point.face));
    sum += std::abs(degrees(truth - got));
    ++n;
  }
  return n ? sum / double(n) : 0.0;
}

TEST(FsRemeshing, FandiskKeepsItsFeatureLines) {
  const SurfaceMesh input = read_mesh(test::data_dir() / "meshes" / "fandisk.off").mesh;
  const FsRemeshing sensitive =
      fs_remesh(input, {.target_faces = 4000, .embedding = {.sensitivity = 0.05}});
  const FsRemeshing uniform =
      fs_remesh(input, {.target_faces = 4000, .embedding = {.sensitivity = 0}});
  const double edge = mean_edge_length(sensitive.mesh.mesh);
  const double sharp = crease_angle_error(input, sensitive.mesh.mesh, 0.5 * edge);
  const double blunt = crease_angle_error(input, uniform.mesh.mesh, 0.5 * edge);
  // Measured half an edge either side: 2.8 degrees off the input's angle, 65 without w.
  EXPECT_LT(sharp, 5.0);
  EXPECT_GT(blunt, 30.0);
  const FsMeshQuality qs = fs_mesh_quality(input, sensitive.mesh);
  const FsMeshQuality qu = fs_mesh_quality(input, uniform.mesh);
  EXPECT_LT(qs.hausdorff, 0.6 * qu.hausdorff);
  EXPECT_LT(qs.hausdorff, 0.3 * qs.mean_edge_length);
  EXPECT_GT(qs.quality_r6.p5, 0.8);
}

TEST(FsRemeshing, SphereGetsNearUniformTriangles) {
  const SurfaceMesh input = make_sphere(5);
  const FsRemeshing r = fs_remesh(input, {.target_faces = 2000});
  const SurfaceMesh& m = r.mesh.mesh;
  EXPECT_NEAR(double(m.n_faces()), 2000, 100);
  const FsMeshQuality q = fs_mesh_quality(input, r.mesh);
  EXPECT_GT(q.quality_r3.mean, 0.93);
  EXPECT_GT(q.quality_r3.p5, 0.75);
  const EdgeData<double> lengths = edge_lengths(m);
  double sum = 0, squares = 0;
  for (double l : lengths.raw()) sum += l, squares += l * l;
  const double mean = sum / double(m.n_edges());
  EXPECT_LT(std::sqrt(squares / double(m.n_edges()) - mean * mean), 0.15 * mean);
  // Chords of a unit sphere sag by about l^2 / 8.
  EXPECT_LT(q.hausdorff, 0.25 * mean);
  for (Vertex v : m.vertices()) ASSERT_NEAR(m.position(v).norm(), 1.0, 0.01);
}

TEST(FsRemeshing, AutomaticNormalsAveragePatchesOnAFineNoisyScan) {
  // A sphere of 81,920 faces with radial noise of 0.3 mean edges: remeshed to 4,000 faces
  // (an edge spans 4.5 input edges) its one-ring normals put noise into every R^6 length.
  // (R^6 quality p5 0.92 against 0.86, Hausdorff 0.17 edges against 0.20; the 2-ring quadric
  // fit's 0.90 and 0.18.)
  SurfaceMesh input = make_sphere(6);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.3 * mean_edge_length(input));
  for (Vertex v : input.vertices()) input.position(v) *= 1 + noise(rng);
  const FsRemeshing patch = fs_remesh(input, {.target_faces = 4000});
  const FsRemeshing one =
      fs_remesh(input, {.target_faces = 4000, .embedding = {.normals = FsNormals::OneRing}});
  EXPECT_EQ(patch.embedding.estimate, FsNormals::Patch);
  EXPECT_EQ(one.embedding.estimate, FsNormals::OneRing);
  // Half the edge of 4,000 equilateral triangles of the input's area (4 pi before the noise).
  EXPECT_NEAR(patch.embedding.patch_radius,
              0.5 * std::sqrt(4 * surface_area(input) / (std::sqrt(3.0) * 4000)), 1e-12);
  const FsMeshQuality qp = fs_mesh_quality(input, patch.mesh);
  const FsMeshQuality qo = fs_mesh_quality(input, one.mesh);
  EXPECT_GT(qp.quality_r6.p5, qo.quality_r6.p5 + 0.03);
  EXPECT_LT(qp.hausdorff / qp.mean_edge_length, qo.hausdorff / qo.mean_edge_length);
  EXPECT_NEAR(double(patch.mesh.mesh.n_faces()), 4000, 100);
  // Uniform remeshing (w = 0) gives the normals no weight, and no estimate beyond the one-ring.
  EXPECT_EQ(
      fs_remesh(input, {.target_faces = 4000, .embedding = {.sensitivity = 0}}).embedding.estimate,
      FsNormals::OneRing);
  // 6,000 faces ask for edges of 3.7 input edges: the one-ring normals, as asked explicitly.
  const FsRemeshing near = fs_remesh(input, {.target_faces = 6000});
  EXPECT_EQ(near.embedding.estimate, FsNormals::OneRing);
  EXPECT_EQ(near.mesh.mesh.positions().raw(),
            fs_remesh(input, {.target_faces = 6000, .embedding = {.normals = FsNormals::OneRing}})
                .mesh.mesh.positions()
                .raw());
}

TEST(FsRemeshing, ASharedTreeChangesNothing) {
  // The CLI builds the input's closest-point tree once for the remeshing, the hierarchy and
  // the quality measures; each overload on the mesh builds its own.
  const SurfaceMesh input = make_cylinder({.radius = 1, .length = 3, .around = 48, .along = 24});
  const ClosestPointQuery tree(input);
  const FsRemeshing own = fs_remesh(input, {.target_faces = 600});
  const FsRemeshing shared = fs_remesh(tree, {.target_faces = 600});
  ASSERT_EQ(shared.mesh.mesh.n_faces(), own.mesh.mesh.n_faces());
  EXPECT_EQ(shared.mesh.mesh.positions().raw(), own.mesh.mesh.positions().raw());
  const FsHierarchy a = fs_hierarchy(input, own, {.levels = 1});
  const FsHierarchy b = fs_hierarchy(tree, shared, {.levels = 1});
  EXPECT_EQ(b.levels.back().face_of_input, a.levels.back().face_of_input);
  EXPECT_EQ(fs_mesh_quality(tree, shared.mesh).hausdorff,
            fs_mesh_quality(input, own.mesh).hausdorff);
}

TEST(FsRemeshing, KeepsBoundariesAndTopology) {
  const SurfaceMesh input = make_cylinder({.radius = 1, .length = 3, .around = 96, .along = 48});
  const FsRemeshing r = fs_remesh(input, {.target_faces = 1500});
  const SurfaceMesh& m = r.mesh.mesh;
  test::expect_valid_connectivity(m);
  EXPECT_EQ(boundary_loops(m).size(), 2u);
  EXPECT_EQ(test::euler_characteristic(m), test::euler_characteristic(input));
  for (Vertex v : m.vertices()) {
    const Vec3& p = m.position(v);
    ASSERT_NEAR(std::hypot(p.x(), p.y()), 1.0, 0.01);
    if (m.is_boundary(v)) {
      ASSERT_TRUE(std::abs(p.z()) < 1e-9 || std::abs(p.z() - 3) < 1e-9) << "vertex " << v.idx();
    }
  }
  EXPECT_NEAR(double(m.n_faces()), 1500, 75);
}

TEST(FsRemeshing, WorksOnTheSharedMeshes) {
  for (const char* name : {"fandisk.off", "elephant.off", "lion-head.off", "ChineseDragon-10kv.off",
                           "armadillo.off", "bunny00.off"}) {
    SCOPED_TRACE(name);
    const SurfaceMesh input = read_mesh(test::data_dir() / "meshes" / name).mesh;
    const FsRemeshing r = fs_remesh(input, {.target_faces = 3000});
    const SurfaceMesh& m = r.mesh.mesh;
    test::expect_valid_connectivity(m);
    EXPECT_EQ(test::euler_characteristic(m), test::euler_characteristic(input));
    EXPECT_EQ(boundary_loops(m).size(), boundary_loops(input).size());
    EXPECT_NEAR(double(m.n_faces()), 3000, 300);
    const FsMeshQuality q = fs_mesh_quality(input, r.mesh);
    EXPECT_GT(q.quality_r6.mean, 0.9);
    // Measured 0.19 (fandisk) to 0.52 (the dragon's thin horns and whiskers) mean edges.
    EXPECT_LT(q.hausdorff, 0.6 * q.mean_edge_length);
    EXPECT_GT(q.quality_r6.p5, 0.75);
    for (Vertex v : m.vertices()) {
      ASSERT_LT((position(input, r.mesh.on_input[v]) - m.position(v)).norm(), 1e-9);
      ASSERT_LT((r.embedding.point(input, r.mesh.on_input[v]) - r.mesh.points[v]).norm(), 1e-12);
    }
  }
}

TEST(FsRemeshing, RefusesBadOptions) {
  const SurfaceMesh sphere = make_sphere(2);
  EXPECT_THROW(fs_remesh(sphere, {.target_faces = kMinTargetFaces - 1}), InvalidInput);
  EXPECT_THROW(fs_remesh(sphere, {.iterations = 0}), InvalidInput);
  EXPECT_THROW(fs_remesh(SurfaceMesh()), InvalidInput);
  // A triangle soup: each face of the sphere with its own corners.
  std::vector<Vec3> corners;
  std::vector<std::array<Index, 3>> triangles;
  for (Face f : sphere.faces()) {
    const Index first = Index(corners.size());
    for (Vertex v : sphere.face_vertices(f)) corners.push_back(sphere.position(v));
    triangles.push_back({first, first + 1, first + 2});
  }
  EXPECT_THROW(fs_remesh(make_mesh(corners, triangles)), InvalidInput);
  // More faces than 64 x the input's (at least 1M) add no detail; 50M grew past 10 GB.
  EXPECT_EQ(max_remeshed_faces(sphere.n_faces()), 1'000'000u);
  EXPECT_EQ(max_remeshed_faces(100'000), 6'400'000u);
  EXPECT_THROW(fs_remesh(sphere, {.target_faces = 1'000'001}), InvalidInput);
  // Collinear points: faces, but no area to tile.
  const SurfaceMesh line = make_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}},
                                     std::vector<std::array<Index, 3>>{{0, 1, 2}, {2, 1, 3}});
  EXPECT_THROW(fs_remesh(line), InvalidInput);
}

TEST(FsRemeshing, TheSmallestTargetGivesAValidMeshOnTheSurface) {
  const SurfaceMesh input = read_mesh(test::data_dir() / "meshes" / "fandisk.off").mesh;
  const FsRemeshing r = fs_remesh(input, {.target_faces = kMinTargetFaces});
  test::expect_valid_connectivity(r.mesh.mesh);
  EXPECT_EQ(test::euler_characteristic(r.mesh.mesh), test::euler_characteristic(input));
  EXPECT_NEAR(double(r.mesh.mesh.n_faces()), double(kMinTargetFaces), 20);
  const FsMeshQuality q = fs_mesh_quality(input, r.mesh);
  EXPECT_LT(q.hausdorff, q.mean_edge_length);
}

}  // namespace
}  // namespace reliefseg
