#include "reliefseg/relief/contour_region.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/synth/primitives.h"
#include "snake/snake_test_support.h"

namespace reliefseg {
namespace {

/// Even-odd point in polygon in the xy plane, and the distance to its edges.
bool inside_polygon(const std::vector<Vec3>& polygon, const Vec3& p, double& edge_distance) {
  bool inside = false;
  edge_distance = 1e300;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec3 &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
    const Vec3 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    edge_distance = std::min(edge_distance, (p - (a + t * ab)).norm());
  }
  return inside;
}

SnakeCurve snake_of(const ClosestPointQuery& surface, const Curve& curve) {
  SnakeCurve snake{.closed = curve.closed};
  for (const Vec3& p : curve.points) snake.snaxels.push_back(surface.closest(p));
  return snake;
}

TEST(ContourRegion, AClosedContourBoundsWhatItEnclosesWhicheverItsOrientation) {
  const SurfaceMesh mesh = make_plane({.nx = 50, .ny = 50, .jitter = 0.3});
  const ClosestPointQuery surface(mesh);
  for (bool reversed : {false, true}) {
    Curve circle = test::circle(0.5, 0.5, 0.3, 40);
    // A dent, so that some points are nearest a concave corner.
    circle.points[10] = Vec3(0.5, 0.65, 0);
    if (reversed) std::reverse(circle.points.begin(), circle.points.end());
    const std::vector<Contour> contours{{snake_of(surface, circle), SnakeSide::Enclosed}};
    const std::vector<int> labels = contour_region(mesh, contours);
    int wrong = 0;
    for (Vertex v : mesh.vertices()) {
      double edge = 0;
      const bool inside = inside_polygon(circle.points, mesh.position(v), edge);
      if (edge < 1e-6) continue;  // on the contour itself
      wrong += labels[v.idx()] != (inside ? 1 : 0);
    }
    EXPECT_EQ(wrong, 0) << reversed;
  }
}

TEST(ContourRegion, ComponentsWithoutAContourAreBackground) {
  // The plane and, floating over what the contour encloses, a loose square: its vertices'
  // nearest contour points put them inside, but no contour lies on their component.
  const SurfaceMesh plane = make_plane({.nx = 30, .ny = 30});
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> triangles;
  for (Vertex v : plane.vertices()) points.push_back(plane.position(v));
  for (Face f : plane.faces()) {
    const auto [a, b, c] = plane.face_vertices(f);
    triangles.push_back({a.idx(), b.idx(), c.idx()});
  }
  const Index first = Index(points.size());
  for (const Vec3& p : {Vec3(0.45, 0.45, 0.2), Vec3(0.55, 0.45, 0.2), Vec3(0.55, 0.55, 0.2),
                        Vec3(0.45, 0.55, 0.2)}) {
    points.push_back(p);
  }
  triangles.push_back({first, Index(first + 1), Index(first + 2)});
  triangles.push_back({first, Index(first + 2), Index(first + 3)});
  const SurfaceMesh mesh = make_mesh(points, triangles);
  const ClosestPointQuery surface(mesh);
  const std::vector<Contour> contours{
      {snake_of(surface, test::circle(0.5, 0.5, 0.3, 40)), SnakeSide::Enclosed}};
  const std::vector<int> labels = contour_region(mesh, contours);
  EXPECT_EQ(labels[plane.n_vertices() / 2], 1);  // the plane's centre
  for (Index v = first; v < first + 4; ++v) EXPECT_EQ(labels[v], 0) << v;
  const VertexData<double> distance = signed_contour_distance(mesh, contours);
  for (Index v = first; v < first + 4; ++v) EXPECT_LT(distance[Vertex(v)], 0) << v;
}

TEST(ContourRegion, OpenContoursBoundTheSideTheyMovedInto) {
  const SurfaceMesh mesh = make_plane({.nx = 40, .ny = 40});
  const ClosestPointQuery surface(mesh);
  Curve lower{.closed = false}, upper{.closed = false};
  for (int k = 0; k <= 20; ++k) {
    lower.points.push_back(Vec3(0.05 * k, 0.3, 0));
    upper.points.push_back(Vec3(1 - 0.05 * k, 0.7, 0));
  }
  // Both travel with the band on their left.
  const std::vector<Contour> contours{{snake_of(surface, lower), SnakeSide::Left},
                                      {snake_of(surface, upper), SnakeSide::Left}};
  const std::vector<int> labels = contour_region(mesh, contours);
  for (Vertex v : mesh.vertices()) {
    const double y = mesh.position(v).y();
    if (std::abs(y - 0.3) < 1e-9 || std::abs(y - 0.7) < 1e-9) continue;
    EXPECT_EQ(labels[v.idx()], y > 0.3 && y < 0.7 ? 1 : 0) << y;
  }
  EXPECT_THROW(contour_region(mesh, {}), InvalidInput);
  std::vector<Contour> enclosing = contours;  // an open contour encloses nothing
  enclosing[0].side = SnakeSide::Enclosed;
  EXPECT_THROW(contour_region(mesh, enclosing), InvalidInput);
}

TEST(ContourRegion, TheBoundaryRunsAwayFromTheContoursWhereTheirSidesDisagree) {
  const SurfaceMesh mesh = make_plane({.nx = 60, .ny = 61});  // y = 0.5 between two rows
  const ClosestPointQuery surface(mesh);
  Curve lower{.closed = false}, upper{.closed = false};
  for (int k = 0; k <= 20; ++k) {
    lower.points.push_back(Vec3(0.05 * k, 0.3, 0));
    upper.points.push_back(Vec3(1 - 0.05 * k, 0.7, 0));
  }
  std::vector<Contour> contours{{snake_of(surface, lower), SnakeSide::Left},
                                {snake_of(surface, upper), SnakeSide::Left}};
  const auto off = [&](double clearance) {
    return boundary_off_contours(mesh, signed_contour_distance(mesh, contours), clearance);
  };
  // The band between them: the region's boundary is the two contours.
  EXPECT_EQ(off(0.1), 0);
  // The upper one now has the relief above it, as the lower one has: the region flips along
  // y = 0.5, halfway between them, across the plane.
  contours[1].side = SnakeSide::Right;
  EXPECT_NEAR(off(0.1), 1, 1e-9);
  // Beyond the clearance only: with the contours nearer than it to y = 0.5, nothing.
  EXPECT_EQ(off(0.25), 0);
  // Past an open contour's end, short of the border, the boundary runs on along y = 0.3:
  // from 0.1 beyond the end at x = 0.5 to the border at x = 1, within a cell.
  Curve half{.closed = false};
  for (int k = 0; k <= 10; ++k) half.points.push_back(Vec3(0.05 * k, 0.3, 0));
  contours = {{snake_of(surface, half), SnakeSide::Left}};
  EXPECT_NEAR(off(0.1), 0.4, 1.0 / 60);
}

TEST(ContourRegion, AContourInsideAnotherIsAHoleOfTheRelief) {
  const SurfaceMesh mesh = make_plane({.nx = 50, .ny = 50, .jitter = 0.3});
  const ClosestPointQuery surface(mesh);
  // Around a ring, in its hole, inside an island in that hole, elsewhere, and an open one.
  const std::vector<SnakeCurve> contours{
      snake_of(surface, test::circle(0.35, 0.5, 0.3, 40)),
      snake_of(surface, test::circle(0.35, 0.5, 0.15, 30)),
      snake_of(surface, test::circle(0.35, 0.5, 0.05, 12)),
      snake_of(surface, test::circle(0.85, 0.5, 0.1, 12)),
      snake_of(surface, {.closed = false, .points = {Vec3(0.7, 0.02, 0), Vec3(0.98, 0.1, 0)}})};
  const SurfaceContext at(mesh);
  EXPECT_EQ(hole_contours(at, contours), (std::vector<bool>{false, true, false, false, false}));
  // Moving outwards, the hole's contour leaves its inside out of the region.
  const std::vector<int> region = contour_region(
      mesh,
      std::vector<Contour>{{contours[0], SnakeSide::Enclosed}, {contours[1], SnakeSide::Outside}});
  for (Vertex v : mesh.vertices()) {
    const double r = (mesh.position(v) - Vec3(0.35, 0.5, 0)).norm();
    if (std::abs(r - 0.3) < 0.02 || std::abs(r - 0.15) < 0.02) continue;  // on a polygon's chord
    EXPECT_EQ(region[v.idx()], r < 0.3 && r > 0.15) << r;
  }
  // One closed contour, or none: nothing to be a hole of.
  EXPECT_EQ(hole_contours(at, std::span(contours).subspan(1, 1)), std::vector<bool>{false});
  EXPECT_TRUE(hole_contours(at, {}).empty());
}

TEST(ContourRegion, ContoursThatNoLongerNestAsTheirSidesSayAreFound) {
  const SurfaceMesh mesh = make_plane({.nx = 50, .ny = 50, .jitter = 0.3});
  const ClosestPointQuery surface(mesh);
  const SnakeCurve ring = snake_of(surface, test::circle(0.4, 0.5, 0.3, 40));
  const SnakeCurve hole = snake_of(surface, test::circle(0.4, 0.5, 0.1, 20));
  const SnakeCurve open =
      snake_of(surface, {.closed = false, .points = {Vec3(0.7, 0.02, 0), Vec3(0.98, 0.1, 0)}});
  using Contours = std::vector<Contour>;
  const SurfaceContext at(mesh);
  EXPECT_FALSE(misnested_contour(
      at,
      Contours{{ring, SnakeSide::Enclosed}, {hole, SnakeSide::Outside}, {open, SnakeSide::Left}}));
  // The contour round the relief shrank to a small loop beside its hole's contour: the hole
  // lies inside nothing, and the region reaches from the hole's contour to the patch's edge.
  const SnakeCurve shrunk = snake_of(surface, test::circle(0.6, 0.5, 0.04, 8));
  const Contours lost{{shrunk, SnakeSide::Enclosed}, {hole, SnakeSide::Outside}};
  EXPECT_EQ(misnested_contour(at, lost), std::optional<std::size_t>(1));
  const std::vector<int> region = contour_region(mesh, lost);
  EXPECT_GT(std::count(region.begin(), region.end(), 1), std::ptrdiff_t(mesh.n_vertices() / 4));
  // A contour round a relief inside another one.
  EXPECT_EQ(
      misnested_contour(at, Contours{{ring, SnakeSide::Enclosed}, {hole, SnakeSide::Enclosed}}),
      std::optional<std::size_t>(1));
}

TEST(ContourRegion, AHolesContourThatEnclosesLessThanAnEdgeSquaredCollapsed) {
  const SurfaceMesh mesh = make_plane({.nx = 50, .ny = 50, .jitter = 0.3});
  const SurfaceContext at(mesh);
  const ClosestPointQuery& surface = at.surface;
  const SnakeCurve ring = snake_of(surface, test::circle(0.4, 0.5, 0.3, 40));
  const SnakeCurve hole = snake_of(surface, test::circle(0.4, 0.5, 0.1, 20));
  // A sliver a tenth of an edge wide (the plane's edges are 0.02 long).
  const SnakeCurve sliver = snake_of(
      surface, {.closed = true,
                .points = {Vec3(0.401, 0.501, 0), Vec3(0.409, 0.5012, 0), Vec3(0.405, 0.5025, 0)}});
  using Contours = std::vector<Contour>;
  EXPECT_TRUE(collapsed_holes(at, Contours{{ring, SnakeSide::Enclosed}, {hole, SnakeSide::Outside}})
                  .empty());
  EXPECT_EQ(collapsed_holes(at, Contours{{ring, SnakeSide::Enclosed},
                                         {sliver, SnakeSide::Outside},
                                         {hole, SnakeSide::Outside}}),
            std::vector<std::size_t>{1});
  // Only holes: a contour round a relief that encloses nothing is missing_parts' to refuse.
  EXPECT_TRUE(collapsed_holes(at, Contours{{sliver, SnakeSide::Enclosed}}).empty());
}

TEST(ContourRegion, InitialContoursTakeTheirSides) {
  const SurfaceMesh mesh = make_plane({.nx = 50, .ny = 50, .jitter = 0.3});
  const SurfaceContext at(mesh);
  const Curve open{.closed = false, .points = {Vec3(0.75, 0.02, 0), Vec3(0.95, 0.1, 0)}};
  const std::vector<Contour> contours = initial_contours(
      at,
      std::vector<Curve>{test::circle(0.35, 0.5, 0.3, 40), test::circle(0.35, 0.5, 0.15, 30), open},
      0.05, [](const SnakeCurve&) { return SnakeSide::Right; });
  ASSERT_EQ(contours.size(), 3u);
  EXPECT_EQ(contours[0].side, SnakeSide::Enclosed);
  EXPECT_EQ(contours[1].side, SnakeSide::Outside);  // a hole
  EXPECT_EQ(contours[2].side, SnakeSide::Right);    // as open_side says
  EXPECT_FALSE(contours[2].curve.closed);
}

}  // namespace
}  // namespace reliefseg
