#include "reliefseg/core/annotations.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "reliefseg/core/errors.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

namespace fs = std::filesystem;

class Annotations : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("reliefseg-annotations-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path file(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
  // 1 x 1 plane, 41 x 41 vertices, mean edge ~0.03.
  SurfaceMesh plane_ = make_plane({.nx = 40, .ny = 40});
};

TEST_F(Annotations, SpotsAndCurvesRoundTrip) {
  const TrainingSpots spots{.relief = {{.center = Vec3(0.5, 0.5, 0), .radius = 0.1}},
                            .background = {{.vertex = 3, .radius = 0.05}}};
  write_spots(dir_ / "spots.json", spots);
  const TrainingSpots back = read_spots(dir_ / "spots.json");
  ASSERT_EQ(back.relief.size(), 1u);
  EXPECT_EQ(back.relief[0].center, spots.relief[0].center);
  EXPECT_FALSE(back.relief[0].vertex);
  EXPECT_EQ(back.background[0].vertex, 3u);
  EXPECT_EQ(back.background[0].radius, 0.05);

  const std::vector<Curve> curves = {{.closed = false, .points = {{0, 0, 0}, {1, 0, 0}}},
                                     {.closed = true, .points = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}}};
  write_curves(dir_ / "c.json", curves);
  const std::vector<Curve> read = read_curves(dir_ / "c.json");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_FALSE(read[0].closed);
  EXPECT_EQ(read[1].points[2], Vec3(0, 1, 1));
}

TEST_F(Annotations, MalformedFilesNameTheItem) {
  EXPECT_NE(error_of([&] { read_spots(file("a.json", "{\"relief\": [")); }).find("invalid JSON"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_spots(file("b.json", R"({"relief": [{"center": [0, 0, 0]}]})"));
            }).find("relief[0]: 'radius' must be a positive number"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_spots(file("c.json", R"({"background": [{"radius": 1}]})"));
            }).find("background[0]: needs 'center' or 'vertex'"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_curves(file("d.json", R"({"contours": [{"points": [[0, 0]]}]})"));
            }).find("contours[0].points[0]: expected [x, y, z]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_curves(file("e.json", "[]")); }).find("expected {\"contours\""),
            std::string::npos);
  // A vertex id beyond 32 bits wrapped round to a small one; both a vertex and a centre took
  // the vertex; a number beyond a double escaped as nlohmann's own error.
  EXPECT_NE(error_of([&] {
              read_spots(file("f.json", R"({"relief": [{"vertex": 4294997296, "radius": 1}]})"));
            }).find("relief[0]: vertex id 4294997296 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_spots(file("g.json",
                              R"({"relief": [{"vertex": 3, "center": [0, 0, 0], "radius": 1}]})"));
            }).find("relief[0]: has both 'vertex' and 'center'"),
            std::string::npos);
  const std::string overflow = error_of([&] {
    read_spots(file("h.json", R"({"relief": [{"center": [1e999, 0, 0], "radius": 1}]})"));
  });
  EXPECT_NE(overflow.find("h.json: invalid JSON: number overflow"), std::string::npos) << overflow;
}

TEST_F(Annotations, TextParsesAsItsFileReadsAndNamesTheGivenSource) {
  // The fuzz targets (fuzz/fuzz_read_annotations.cpp) read from memory.
  const std::string spots = R"({"relief": [{"vertex": 2, "radius": 1}], "background": []})";
  EXPECT_EQ(parse_spots(spots, "s").relief[0].vertex,
            read_spots(file("s.json", spots)).relief[0].vertex);
  const std::string curves =
      R"({"contours": [{"closed": false, "points": [[0, 0, 0], [1, 2, 3]]}]})";
  EXPECT_EQ(parse_curves(curves, "c")[0].points[1],
            read_curves(file("c.json", curves))[0].points[1]);
  EXPECT_EQ(error_of([] { parse_curves("{\"contours\": 3}", "memory"); }),
            "memory: top level: expected {\"contours\": [...]}");
}

TEST_F(Annotations, SpotsCoverTheirGeodesicDisc) {
  const TrainingSpots spots{.relief = {{.center = Vec3(0.5, 0.5, 0.01), .radius = 0.2}},
                            .background = {{.vertex = 0, .radius = 0.1}}};
  const SpotVertices vertices = resolve_spots(plane_, spots);
  std::size_t inner = 0;
  for (Vertex v : plane_.vertices())
    inner += (plane_.position(v) - Vec3(0.5, 0.5, 0)).norm() < 0.17;
  std::size_t inner_found = 0;
  for (Vertex v : vertices.relief) {
    const double d = (plane_.position(v) - Vec3(0.5, 0.5, 0)).norm();
    EXPECT_LE(d, 0.2 + 1e-12);  // edge paths are never shorter than the straight line
    inner_found += d < 0.17;
  }
  EXPECT_EQ(inner_found, inner);  // and within 15% of the radius they reach every vertex
  for (Vertex v : vertices.background) EXPECT_LE(plane_.position(v).norm(), 0.1 + 1e-12);
}

TEST_F(Annotations, BadSpotsAreRefusedByName) {
  auto error = [&](const TrainingSpots& spots) {
    return error_of([&] { resolve_spots(plane_, spots); });
  };
  const Spot good{.center = Vec3(0.5, 0.5, 0), .radius = 0.1};
  EXPECT_EQ(error({.relief = {good}}), "no background spots given");
  EXPECT_EQ(error({.background = {good}}), "no relief spots given");
  EXPECT_NE(
      error({.relief = {good, {.center = Vec3(0.5, 0.5, 1), .radius = 0.1}}, .background = {good}})
          .find("relief spot 1: point (0.5, 0.5, 1) is"),
      std::string::npos);
  EXPECT_NE(error({.relief = {good}, .background = {{.vertex = 5000, .radius = 0.1}}})
                .find("background spot 0: vertex 5000 out of range"),
            std::string::npos);
  // Between vertices and smaller than the distance to any of them.
  EXPECT_NE(error({.relief = {good},
                   .background = {{.center = Vec3(0.5 + 0.008, 0.5 + 0.004, 0), .radius = 0.001}}})
                .find("background spot 0 (radius 0.001) covers no vertex"),
            std::string::npos);
}

TEST_F(Annotations, BadCurvesAreRefusedByName) {
  auto error = [&](const std::vector<Curve>& curves) {
    return error_of([&] { check_curves(ClosestPointQuery(plane_), curves); });
  };
  EXPECT_EQ(error({}), "no contour given");
  EXPECT_EQ(error({{.closed = true, .points = {{0, 0, 0}, {1, 0, 0}}}}),
            "contour 0: a closed contour needs at least 3 distinct points, it has 2");
  EXPECT_EQ(error({{.closed = false, .points = {{0, 0, 0}}}}),
            "contour 0: an open contour needs at least 2 distinct points, it has 1");
  // Repeated points count once; a point's repeat after others is a new one.
  const Vec3 a(0.2, 0.2, 0), b(0.4, 0.2, 0);
  EXPECT_EQ(error({{.closed = true, .points = {a, a, a, a}}}),
            "contour 0: a closed contour needs at least 3 distinct points, it has 1");
  EXPECT_EQ(error({{.closed = true, .points = {a, b, b, a + Vec3(0, 1e-9, 0)}}}),
            "contour 0: a closed contour needs at least 3 distinct points, it has 2");
  const Vec3 edge(0, 0.2, 0);  // on the plane's border
  EXPECT_EQ(error({{.closed = false, .points = {edge, b, edge}}}), "");
  EXPECT_NE(
      error({{.closed = false, .points = {{0, 0, 0}, {0.5, 0.5, 3}}}}).find("contour 0 point 1"),
      std::string::npos);
  // A point a little off the surface is snapped; an open contour's ends may stop short of the
  // border by up to kMaxSnapDistance mean edge lengths (0.025 here).
  EXPECT_EQ(error({{.closed = false, .points = {{0, 0, 0.01}, {0.5, 0.9, 0}}}}), "");
  EXPECT_NE(error({{.closed = false, .points = {edge, {0.5, 0.5, 0}}}})
                .find("contour 0: an open contour runs from the mesh's border to its border, but "
                      "its last point is 17.6 mean edge lengths from it (more than 5)"),
            std::string::npos);  // 0.5 from the border, mean edges 0.028 (diagonals included)
  const SurfaceMesh sphere = make_sphere(3);
  EXPECT_EQ(error_of([&] {
              check_curves(ClosestPointQuery(sphere),
                           {{.points = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                            {.closed = false, .points = {{1, 0, 0}, {0, 1, 0}}}});
            }),
            "contour 1 is open, but the mesh has no border for its ends: close the contour");
}

}  // namespace
}  // namespace reliefseg
