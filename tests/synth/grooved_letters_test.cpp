#include "reliefseg/synth/grooved_letters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reliefseg/core/errors.h"
#include "test_support.h"

namespace reliefseg {
namespace {

TEST(GroovedLetters, FlatLettersAtTheCrestsOfTheGrooves) {
  const GroovedLetters scene = make_grooved_letters({.vertices = 20000});
  test::expect_valid_connectivity(scene.mesh);
  EXPECT_NEAR(double(scene.mesh.n_vertices()), 20000, 400);
  ASSERT_EQ(scene.letter.size(), scene.mesh.n_vertices());
  std::size_t count[4] = {0, 0, 0, 0};
  double lowest = 0;
  for (Vertex v : scene.mesh.vertices()) {
    const Vec3& p = scene.mesh.position(v);
    const int letter = scene.letter[v.idx()];
    ASSERT_GE(letter, 0);
    ASSERT_LE(letter, 3);
    ++count[letter];
    if (letter > 0) {
      EXPECT_EQ(p.z(), 0.0) << "letters are flat";
    } else {
      // The grooves' profile: -depth ((1 + cos(2 pi x / period)) / 2)^4, crests at 0.
      const double g = 0.5 + 0.5 * std::cos(2 * std::numbers::pi * p.x() / 2.0);
      EXPECT_NEAR(p.z(), -0.4 * std::pow(g, 4), 1e-12);
      lowest = std::min(lowest, p.z());
    }
  }
  EXPECT_NEAR(lowest, -0.4, 0.02);
  // The letters' areas over the plate's (100 x 70 mm): H 2 x 500 + 80, T 280 + 400, L 500 + 140.
  const double n = double(scene.mesh.n_vertices());
  EXPECT_NEAR(count[1] / n, 1080.0 / 7000, 0.01);
  EXPECT_NEAR(count[2] / n, 680.0 / 7000, 0.01);
  EXPECT_NEAR(count[3] / n, 640.0 / 7000, 0.01);
}

TEST(GroovedLetters, NoiseIsSeeded) {
  const GroovedLetters a = make_grooved_letters({.vertices = 2000, .noise = 0.02, .seed = 3});
  const GroovedLetters b = make_grooved_letters({.vertices = 2000, .noise = 0.02, .seed = 3});
  const GroovedLetters clean = make_grooved_letters({.vertices = 2000, .seed = 3});
  double spread = 0;
  for (Vertex v : a.mesh.vertices()) {
    EXPECT_EQ(a.mesh.position(v), b.mesh.position(v));
    spread = std::max(spread, std::abs(a.mesh.position(v).z() - clean.mesh.position(v).z()));
  }
  EXPECT_GT(spread, 0.02);
  EXPECT_LT(spread, 0.2);
}

TEST(GroovedLetters, RefusesBadOptions) {
  EXPECT_THROW(make_grooved_letters({.vertices = 999}), InvalidInput);
  EXPECT_THROW(make_grooved_letters({.groove_period = 0}), InvalidInput);
  EXPECT_THROW(make_grooved_letters({.groove_depth = -1}), InvalidInput);
  EXPECT_THROW(make_grooved_letters({.stroke = 13}), InvalidInput);
  EXPECT_THROW(make_grooved_letters({.noise = -0.1}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
