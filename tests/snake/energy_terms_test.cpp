#include "reliefseg/snake/energy_terms.h"

#include <gtest/gtest.h>

#include "reliefseg/core/errors.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

/// Three snaxels in a straight line along x on a plane, segment length 0.2; the middle one's
/// inward direction is +y and its candidates lie 0.1 (half a segment) apart across the curve.
struct StraightCurve {
  SurfaceMesh mesh = make_plane();
  ClosestPointQuery surface{mesh};
  SnakeCurve curve{.closed = false};
  std::vector<ClosestPoint> candidates;
  StraightCurve() {
    for (double x : {0.3, 0.5, 0.7}) curve.snaxels.push_back(surface.closest(Vec3(x, 0.5, 0)));
    for (int k = -2; k <= 2; ++k)
      candidates.push_back(surface.closest(Vec3(0.5, 0.5 + 0.1 * k, 0)));
  }
  SnaxelContext context() const {
    return {curve, 1, Vec3::UnitZ(), Vec3::UnitY(), 0.2, candidates};
  }
};

TEST(EnergyTerms, DeflationPullsInwardsInSegmentLengths) {
  const StraightCurve s;
  DeflationEnergy deflation(1);
  deflation.begin_snaxel(s.context());
  for (int k = -2; k <= 2; ++k) {
    EXPECT_NEAR(deflation.energy(s.context(), s.candidates[std::size_t(k + 2)]), -0.5 * k, 1e-9);
  }
}

TEST(EnergyTerms, BalancedDeflationRisesAgainstTheInternalEnergyUpToHalfItsWeight) {
  const StraightCurve s;
  // Bending of the middle snaxel moved by d across: (2 d / L)^2, so 1 at the first inward
  // candidate (d = L / 2) and 4 at the second (d = L): the largest rise per segment length of
  // inward displacement is 4.
  BendingEnergy bending(1);
  DeflationEnergy weak(1, {&bending}), strong(10, {&bending});
  weak.begin_snaxel(s.context());
  strong.begin_snaxel(s.context());
  const ClosestPoint& first_in = s.candidates[3];
  // Weight 1: the rise of 4 is capped at half the weight, 1 + 0.5 per segment length.
  EXPECT_NEAR(weak.energy(s.context(), first_in), -1.5 * 0.5, 1e-9);
  // Weight 10: the rise of 4 is 0.4 of it, 1 + 0.4.
  EXPECT_NEAR(strong.energy(s.context(), first_in), -1.4 * 0.5, 1e-9);
  EXPECT_NEAR(strong.energy(s.context(), s.curve.snaxels[1]), 0, 1e-12);
  EXPECT_THROW(DeflationEnergy(0, {&bending}), InvalidInput);
  EXPECT_NO_THROW(DeflationEnergy(0));
}

}  // namespace
}  // namespace reliefseg
