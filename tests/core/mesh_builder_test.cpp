#include "reliefseg/core/mesh_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

PolygonSoup soup(std::vector<Vec3> points, std::vector<std::vector<Index>> faces) {
  PolygonSoup s;
  s.points = std::move(points);
  for (const auto& f : faces) s.add_face(f);
  return s;
}

std::string error_of(const PolygonSoup& s, const BuildOptions& options = {}) {
  try {
    build_mesh(s, options);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

const std::vector<Vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

TEST(BuildMesh, KeepsInputOrderOfVerticesAndFaces) {
  const BuiltMesh built = build_mesh(soup(kSquare, {{0, 1, 2}, {0, 2, 3}}));
  test::expect_valid_connectivity(built.mesh);
  const auto f1 = built.mesh.face_vertices(Face(1));
  EXPECT_EQ(f1[0], Vertex(0));
  EXPECT_EQ(f1[1], Vertex(2));
  EXPECT_EQ(f1[2], Vertex(3));
  EXPECT_EQ(built.mesh.position(Vertex(2)), kSquare[2]);
  EXPECT_TRUE(built.report.is_manifold());
}

TEST(BuildMesh, TriangulatesPolygonsAndMapsTrianglesToThem) {
  const BuiltMesh built =
      build_mesh(soup({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 1, 0}, {3, 3, 0}},
                      {{0, 1, 2, 3, 4}, {2, 5, 3}}));
  EXPECT_EQ(built.mesh.n_faces(), 4u);
  EXPECT_EQ(built.report.triangulated_polygons, 1u);
  EXPECT_EQ(built.input_face, (std::vector<Index>{0, 0, 0, 1}));
  test::expect_valid_connectivity(built.mesh);
}

TEST(BuildMesh, RejectsNonFiniteCoordinatesWithCount) {
  const double nan = std::nan("");
  const std::string message =
      error_of(soup({{0, 0, 0}, {nan, 0, 0}, {1, INFINITY, 0}}, {{0, 1, 2}}), {.source = "m.off"});
  EXPECT_NE(message.find("m.off: 2 vertices have NaN or infinite coordinates (first: vertex 1)"),
            std::string::npos)
      << message;
}

TEST(BuildMesh, RejectsCoordinatesWhoseSquaresOverflow) {
  // 1e200 squared is infinite; 1e100 squared is not, and builds.
  const std::string message =
      error_of(soup({{0, 0, 0}, {1e200, 0, 0}, {0, -1e151, 0}}, {{0, 1, 2}}), {.source = "m.off"});
  EXPECT_NE(message.find("m.off: 2 vertices have coordinates beyond 1e+150 in magnitude, whose "
                         "squares overflow (first: vertex 1)"),
            std::string::npos)
      << message;
  EXPECT_NO_THROW(build_mesh(soup({{0, 0, 0}, {1e100, 0, 0}, {0, 1e100, 0}}, {{0, 1, 2}})));
}

TEST(BuildMesh, ReverseOrientationFlipsEveryNormalAndKeepsTheIds) {
  const SurfaceMesh sphere = make_sphere(1.0);
  const SurfaceMesh reversed = reverse_orientation(sphere);
  ASSERT_EQ(reversed.n_vertices(), sphere.n_vertices());
  ASSERT_EQ(reversed.n_faces(), sphere.n_faces());
  for (Face f : sphere.faces()) {
    EXPECT_NEAR((face_normal(reversed, f) + face_normal(sphere, f)).norm(), 0, 1e-12);
    const auto [a, b, c] = sphere.face_vertices(f);
    const auto [x, y, z] = reversed.face_vertices(f);
    EXPECT_EQ(std::set<Index>({a.idx(), b.idx(), c.idx()}),
              std::set<Index>({x.idx(), y.idx(), z.idx()}));
  }
  for (Vertex v : sphere.vertices()) EXPECT_EQ(reversed.position(v), sphere.position(v));
  test::expect_valid_connectivity(reversed);
}

TEST(BuildMesh, RejectsBadIndices) {
  EXPECT_NE(error_of(soup(kSquare, {{0, 1, 7}})).find("refers to vertex 7"), std::string::npos);
  EXPECT_NE(error_of(soup(kSquare, {{0, 1, 1}})).find("repeats vertex 1"), std::string::npos);
  EXPECT_NE(error_of(soup(kSquare, {{0, 1}})).find("has 2 vertices"), std::string::npos);
}

TEST(BuildMesh, RejectsAShortFaceAfterAPolygon) {
  // Found by fuzzing: the triangle count must come from the faces, not from the index total.
  PolygonSoup s = soup({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 1, 0}}, {{0, 1, 2, 3, 4}});
  s.face_offsets.push_back(s.indices.size());  // a face without vertices
  EXPECT_NE(error_of(s).find("face 1 has 0 vertices"), std::string::npos);
}

TEST(BuildMesh, ReportsAndKeepsDegenerateFaces) {
  const BuiltMesh built = build_mesh(
      soup({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}}, {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}}));
  EXPECT_EQ(built.report.degenerate_faces, 1u);
  EXPECT_EQ(built.report.first_degenerate_face, 2u);
  EXPECT_EQ(built.mesh.n_faces(), 3u);
  test::expect_valid_connectivity(built.mesh);
}

// Three triangles on one edge (a "book" of pages).
PolygonSoup book() {
  return soup({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}},
              {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
}

TEST(BuildMesh, SplitsNonManifoldEdges) {
  const BuiltMesh built = build_mesh(book());
  test::expect_valid_connectivity(built.mesh);
  EXPECT_EQ(built.report.non_manifold_edges, 1u);
  EXPECT_FALSE(built.report.is_manifold());
  // The third page is cut off: its two edge vertices get copies mapped back to 0 and 1.
  EXPECT_EQ(built.mesh.n_vertices(), 7u);
  EXPECT_EQ(built.input_vertex[5], 0u);
  EXPECT_EQ(built.input_vertex[6], 1u);
  EXPECT_EQ(connected_components(built.mesh).count, 2u);
}

TEST(BuildMesh, RefusesNonManifoldEdgesWhenAsked) {
  const std::string message =
      error_of(book(), {.non_manifold = NonManifoldPolicy::Refuse, .source = "book.obj"});
  EXPECT_NE(message.find("book.obj: non-manifold edge between vertices 0 and 1 (3 faces)"),
            std::string::npos)
      << message;
}

TEST(BuildMesh, SplitsBowtieVertices) {
  const PolygonSoup bowtie =
      soup({{0, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}}, {{0, 2, 1}, {0, 3, 4}});
  const BuiltMesh built = build_mesh(bowtie);
  test::expect_valid_connectivity(built.mesh);
  EXPECT_EQ(built.report.non_manifold_vertices, 1u);
  EXPECT_EQ(built.report.added_vertices, 1u);
  EXPECT_EQ(built.input_vertex.back(), 0u);
  EXPECT_EQ(built.mesh.position(Vertex(5)), Vec3(0, 0, 0));
  EXPECT_NE(
      error_of(bowtie, {.non_manifold = NonManifoldPolicy::Refuse}).find("non-manifold vertex 0"),
      std::string::npos);
}

TEST(BuildMesh, CutsInconsistentlyOrientedEdges) {
  const BuiltMesh built = build_mesh(soup(kSquare, {{0, 1, 2}, {0, 3, 2}}));
  test::expect_valid_connectivity(built.mesh);
  EXPECT_EQ(built.report.inconsistent_edges, 1u);
  EXPECT_EQ(built.mesh.n_vertices(), 6u);
}

TEST(BuildMesh, HandlesDuplicateFacesAndIsolatedVertices) {
  std::vector<Vec3> points = kSquare;
  points.emplace_back(5, 5, 5);
  const BuiltMesh built = build_mesh(soup(points, {{0, 1, 2}, {0, 1, 2}, {0, 2, 3}}));
  test::expect_valid_connectivity(built.mesh);
  EXPECT_EQ(built.report.isolated_vertices, 1u);
  EXPECT_TRUE(built.mesh.is_isolated(Vertex(4)));
  EXPECT_EQ(built.report.non_manifold_edges + built.report.inconsistent_edges, 3u);
}

/// A closed fan of n triangles round vertex 0 on the unit circle, and a second page glued to
/// its first spoke (0, 1): one vertex of degree n, one non-manifold edge.
PolygonSoup fan_with_a_page(Index n) {
  PolygonSoup s;
  s.points.emplace_back(0, 0, 0);
  for (Index i = 0; i < n; ++i) {
    const double a = 2 * M_PI * double(i) / double(n);
    s.points.emplace_back(std::cos(a), std::sin(a), 0);
  }
  s.points.emplace_back(0.5, 0, 1);
  for (Index i = 0; i < n; ++i) s.add_face(std::vector<Index>{0, 1 + i, 1 + (i + 1) % n});
  s.add_face(std::vector<Index>{0, 1, n + 1});
  return s;
}

TEST(BuildMesh, GluesAVertexOfHighDegreeAndFindsItsNonManifoldEdge) {
  // 100k triangles round one vertex (building cost the square of its degree: 17 s at 131k).
  const Index n = 100'000;
  const BuiltMesh built = build_mesh(fan_with_a_page(n));
  test::expect_valid_connectivity(built.mesh);
  EXPECT_EQ(built.report.non_manifold_edges, 1u);
  EXPECT_EQ(built.report.inconsistent_edges, 0u);
  // The page is cut off along the spoke: the fan stays closed round vertex 0.
  EXPECT_EQ(built.mesh.valence(Vertex(0)), n);
  EXPECT_FALSE(built.mesh.is_boundary(Vertex(0)));
  EXPECT_EQ(built.mesh.n_vertices(), std::size_t(n) + 4);
  EXPECT_EQ(connected_components(built.mesh).count, 2u);
}

// make_mesh builds what the library made itself: a non-manifold result is the maker's bug, and
// its message must not send the user to the input's options.
TEST(BuildMesh, MakeMeshCallsANonManifoldResultTheMakersBug) {
  const std::vector<std::array<Index, 3>> triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  try {
    make_mesh(book().points, triangles, "the remeshing");
    FAIL() << "a non-manifold mesh was accepted";
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("internal error: the remeshing made an invalid mesh: 1 non-manifold edges"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find("non-manifold input"), std::string::npos) << what;
  }
  std::vector<Vec3> points = book().points;
  points[4].x() = std::nan("");
  EXPECT_THROW(make_mesh(points, triangles, "a test"), std::logic_error);
}

}  // namespace
}  // namespace reliefseg
