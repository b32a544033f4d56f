#include "reliefseg/snake/snake_evolution.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"
#include "snake/snake_test_support.h"

namespace reliefseg {
namespace {

/// A plane with a disc of 'relief' labels, and the coarse-phase energy of paper 000 §4.3.1.
struct DiscScene {
  SurfaceMesh mesh = make_plane({.nx = 80, .ny = 80, .jitter = 0.3});
  ClosestPointQuery surface{mesh};
  VertexData<Vec3> normals = vertex_normals(mesh);
  VertexData<double> field;
  static constexpr double kRadius = 0.2;

  DiscScene() {
    std::vector<int> labels(mesh.n_vertices());
    for (Vertex v : mesh.vertices()) {
      labels[v.idx()] = (mesh.position(v) - Vec3(0.5, 0.5, 0)).norm() < kRadius;
    }
    field = classification_energy(mesh, labels);
  }
};

struct CoarseTerms {
  TensionEnergy tension{1};
  BendingEnergy bending{0.3};
  DeflationEnergy deflation{1};
  FieldEnergy feature;
  std::vector<EnergyTerm*> all{&tension, &bending, &deflation, &feature};
  explicit CoarseTerms(const DiscScene& s) : feature(3, s.mesh, s.field) {}
};

TEST(SnakeEvolution, ACoarseSnakeShrinksOntoTheClassificationBoundary) {
  const DiscScene s;
  const CoarseTerms terms(s);
  for (bool reversed : {false, true}) {
    Curve start = test::circle(0.5, 0.5, 0.42, 12);
    if (reversed) std::reverse(start.points.begin(), start.points.end());
    const double segment = 0.04;
    SnakeCurve snake = initial_snake(s.mesh, s.surface, start, segment);
    const EvolutionReport report =
        evolve_snake(snake, s.mesh, s.surface, s.normals, terms.all, {.segment_length = segment});
    EXPECT_TRUE(report.converged) << report.iterations;
    EXPECT_GT(report.seconds, 0);  // the evolution's own time, for report.json
    for (std::size_t i = 0; i < snake.size(); ++i) {
      const double r = (snake.position(i) - Vec3(0.5, 0.5, 0)).norm();
      EXPECT_GT(r, DiscScene::kRadius - 0.02) << i;
      EXPECT_LT(r, DiscScene::kRadius + 0.035) << i;  // a step plus an edge
      EXPECT_LT(snake.snaxels[i].distance, 1e-9);
    }
  }
}

TEST(SnakeEvolution, AShrinkingSnakeStopsAQuarterSegmentOffAnotherContour) {
  // The snake of the test above, with another contour between it and the disc: it shrinks
  // onto that contour and stays a quarter segment (0.01) off it, never across.
  const DiscScene s;
  const CoarseTerms terms(s);
  const double segment = 0.04, wall = 0.3;
  const std::vector<SnakeCurve> others{
      initial_snake(s.mesh, s.surface, test::circle(0.5, 0.5, wall, 48), 0.02)};
  SnakeCurve snake = initial_snake(s.mesh, s.surface, test::circle(0.5, 0.5, 0.42, 12), segment);
  const EvolutionReport report = evolve_snake(snake, s.mesh, s.surface, s.normals, terms.all,
                                              {.segment_length = segment, .obstacles = others});
  EXPECT_TRUE(report.converged) << report.iterations;
  for (std::size_t i = 0; i < snake.size(); ++i) {
    const double r = (snake.position(i) - Vec3(0.5, 0.5, 0)).norm();
    EXPECT_GT(r, wall + 0.25 * segment - 0.001) << i;
    EXPECT_LT(r, wall + 0.035) << i;
  }
}

TEST(SnakeEvolution, AnOpenSnakeMovesToItsSideUpToAStraightBoundary) {
  const DiscScene s;
  // 'Relief' above y = 0.5; a line across the plane at y = 0.1, moving up (its left when
  // travelling in +x), ends sliding along the plane's sides.
  std::vector<int> labels(s.mesh.n_vertices());
  for (Vertex v : s.mesh.vertices()) labels[v.idx()] = s.mesh.position(v).y() > 0.5;
  const VertexData<double> field = classification_energy(s.mesh, labels);
  TensionEnergy tension{1};
  BendingEnergy bending{0.3};
  DeflationEnergy deflation{1};
  FieldEnergy feature{3, s.mesh, field};
  const std::vector<EnergyTerm*> terms{&tension, &bending, &deflation, &feature};
  const Curve line{.closed = false, .points = {Vec3(0, 0.1, 0), Vec3(1, 0.1, 0)}};
  SnakeCurve snake = initial_snake(s.mesh, s.surface, line, 0.04);
  const EvolutionReport report = evolve_snake(snake, s.mesh, s.surface, s.normals, terms,
                                              {.segment_length = 0.04, .side = SnakeSide::Left});
  EXPECT_TRUE(report.converged);
  for (std::size_t i = 0; i < snake.size(); ++i) {
    EXPECT_GT(snake.position(i).y(), 0.5 - 0.035) << i;
    EXPECT_LT(snake.position(i).y(), 0.5) << i;
  }
  EXPECT_NEAR(curve_length(snake), 1.0, 0.05);
}

TEST(SnakeEvolution, AnOpenSnakesRunAlongTheBorderIsCutOff) {
  const DiscScene s;
  // Up the plane's left side, 0.02 in from it, then across: nothing moves it (no energy), and
  // the run along the side gives way to an end where the curve leaves the side. The right
  // end, where the curve meets the side square on, stays.
  const Curve hook{.closed = false,
                   .points = {Vec3(0, 0.1, 0), Vec3(0.02, 0.15, 0), Vec3(0.02, 0.45, 0),
                              Vec3(0.5, 0.45, 0), Vec3(1, 0.45, 0)}};
  SnakeCurve snake = initial_snake(s.mesh, s.surface, hook, 0.04);
  const EvolutionReport report = evolve_snake(snake, s.mesh, s.surface, s.normals, {},
                                              {.segment_length = 0.04, .side = SnakeSide::Left});
  EXPECT_TRUE(report.converged);
  EXPECT_NEAR(snake.position(0).x(), 0, 1e-9);
  EXPECT_NEAR(snake.position(0).y(), 0.45, 0.03);
  for (std::size_t i = 0; i < snake.size(); ++i) EXPECT_GT(snake.position(i).y(), 0.4) << i;
  EXPECT_LT((snake.position(snake.size() - 1) - Vec3(1, 0.45, 0)).norm(), 1e-9);
}

/// Checks that each visit sees the frame of the curve as it stands then (neighbours moved
/// earlier in the same pass included), within the 1.8 degrees the evolution lets it turn
/// before finding it again, and candidates that lie along it.
class FrameProbe : public EnergyTerm {
 public:
  explicit FrameProbe(const DiscScene& s) : EnergyTerm(0), scene_(s) {}
  void begin_snaxel(const SnaxelContext& at) override {
    const SnaxelFrame now =
        snaxel_frames(at.curve, scene_.mesh, scene_.normals, SnakeSide::Enclosed)[at.index];
    stale_ += now.inward.dot(at.inward) < 0.9995;  // never refreshed: 386 of the visits
    const Vec3 step = at.candidates.back().position - at.curve.position(at.index);
    misplaced_ += step.normalized().dot(at.inward) < 0.99;  // the plane's closest point
    ++visits_;
  }
  double energy(const SnaxelContext&, const ClosestPoint&) const override { return 0; }
  int visits_ = 0, stale_ = 0, misplaced_ = 0;

 private:
  const DiscScene& scene_;
};

TEST(SnakeEvolution, EachVisitSeesTheCurveAsItStands) {
  const DiscScene s;
  const CoarseTerms coarse(s);
  FrameProbe probe(s);
  std::vector<EnergyTerm*> terms = coarse.all;
  terms.push_back(&probe);
  SnakeCurve snake = initial_snake(s.mesh, s.surface, test::circle(0.5, 0.5, 0.42, 12), 0.04);
  const EvolutionReport report =
      evolve_snake(snake, s.mesh, s.surface, s.normals, terms, {.segment_length = 0.04});
  EXPECT_GT(report.iterations, 5);
  EXPECT_GT(probe.visits_, 100);
  EXPECT_EQ(probe.stale_, 0);
  EXPECT_EQ(probe.misplaced_, 0);
}

TEST(SnakeEvolution, TheResultDoesNotDependOnTheThreadCount) {
  // Every snaxel's candidates and attraction samples are found in parallel at the start of a
  // pass (again at its visit if a neighbour has moved) and scored in order, so one thread and
  // two give the same curve, bit for bit.
  const DiscScene s;
  const CoarseTerms coarse(s);
  AttractionEnergy attraction(1, s.mesh, s.surface, s.field, 0.06, 0.01);  // 6 samples a side
  std::vector<EnergyTerm*> terms = coarse.all;
  terms.push_back(&attraction);
  const int threads = omp_get_max_threads();
  std::vector<SnakeCurve> results;
  for (int n : {1, 2}) {
    omp_set_num_threads(n);
    SnakeCurve snake = initial_snake(s.mesh, s.surface, test::circle(0.5, 0.5, 0.42, 12), 0.04);
    evolve_snake(snake, s.mesh, s.surface, s.normals, terms, {.segment_length = 0.04});
    results.push_back(std::move(snake));
  }
  omp_set_num_threads(threads);
  ASSERT_EQ(results[0].size(), results[1].size());
  for (std::size_t i = 0; i < results[0].size(); ++i) {
    EXPECT_EQ(results[0].position(i), results[1].position(i)) << i;
  }
}

TEST(SnakeEvolution, RefusesUnusableOptions) {
  const DiscScene s;
  SnakeCurve snake = initial_snake(s.mesh, s.surface, test::circle(0.5, 0.5, 0.3, 8), 0.05);
  const std::vector<EnergyTerm*> none;
  EXPECT_THROW(evolve_snake(snake, s.mesh, s.surface, s.normals, none, {}), InvalidInput);
  EXPECT_THROW(evolve_snake(snake, s.mesh, s.surface, s.normals, none,
                            {.segment_length = 0.05, .candidates = 0}),
               InvalidInput);
  SnakeCurve open = snake;
  open.closed = false;
  EXPECT_THROW(evolve_snake(open, s.mesh, s.surface, s.normals, none, {.segment_length = 0.05}),
               InvalidInput);
}

}  // namespace
}  // namespace reliefseg
