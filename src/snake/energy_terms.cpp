#include "reliefseg/snake/energy_terms.h"

#include <fmt/format.h>

#include <algorithm>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {

double TensionEnergy::energy(const SnaxelContext& at, const ClosestPoint& candidate) const {
  const SnakeCurve& curve = at.curve;
  double e = 0;
  for (std::size_t j : {curve.previous(at.index), curve.next(at.index)}) {
    if (j == at.index) continue;  // an open curve's end
    const double deviation =
        (curve.position(j) - candidate.position).norm() / at.segment_length - 1;
    e += deviation * deviation;
  }
  return e;
}

double BendingEnergy::energy(const SnaxelContext& at, const ClosestPoint& candidate) const {
  const SnakeCurve& curve = at.curve;
  const std::size_t prev = curve.previous(at.index), next = curve.next(at.index);
  if (prev == at.index || next == at.index) return 0;
  return (curve.position(prev) - 2 * candidate.position + curve.position(next)).squaredNorm() /
         (at.segment_length * at.segment_length);
}

namespace {

/// The balancing rise of the deflation, at most this times its weight: without a bound it
/// drives the curve over every feature (paper 000 §2.5 balances, not overpowers).
constexpr double kMaxBoost = 0.5;

/// The candidate's displacement towards the inward side, in segment lengths.
double inward_displacement(const SnaxelContext& at, const ClosestPoint& candidate) {
  return (candidate.position - at.curve.position(at.index)).dot(at.inward) / at.segment_length;
}

}  // namespace

DeflationEnergy::DeflationEnergy(double weight, std::vector<const EnergyTerm*> balanced_against)
    : EnergyTerm(weight), internal_(std::move(balanced_against)) {
  if (!internal_.empty() && !(weight > 0)) {
    throw InvalidInput(fmt::format("a balanced deflation needs a positive weight, not {}", weight));
  }
}

void DeflationEnergy::begin_snaxel(const SnaxelContext& at) {
  boost_ = 0;
  if (internal_.empty()) return;
  const auto internal = [&](const ClosestPoint& c) {
    double e = 0;
    for (const EnergyTerm* term : internal_) e += term->weight() * term->energy(at, c);
    return e;
  };
  const double here = internal(at.curve.snaxels[at.index]);
  for (const ClosestPoint& c : at.candidates) {
    const double d = inward_displacement(at, c);
    if (d > 0) boost_ = std::max(boost_, (internal(c) - here) / d);
  }
  boost_ = std::min(boost_ / weight(), kMaxBoost);
}

double DeflationEnergy::energy(const SnaxelContext& at, const ClosestPoint& candidate) const {
  return -(1 + boost_) * inward_displacement(at, candidate);
}

double FieldEnergy::energy(const SnaxelContext&, const ClosestPoint& candidate) const {
  return interpolate(mesh_, field_, candidate.point);
}

AttractionEnergy::Pull AttractionEnergy::pull(const SnakeCurve& curve, std::size_t i,
                                              const Vec3& inward) const {
  const Vec3& here = curve.position(i);
  const double p_here = interpolate(mesh_, planarity_, curve.snaxels[i].point);
  double best = p_here;
  Pull pull{.inward = inward};
  // Samples k = 1..n on the inward side, then on the other, each one's closest surface point
  // found by a local search from the sample before it (the snaxel for the first on each side):
  // 2-5x faster than the tree's search, the same final contours within 0.002 of kappa on six
  // of the seven scenes (docs/snakes.md).
  const int n = std::max(1, int(reach_ / spacing_));
  Face hint;
  for (int k = 0; k < 2 * n; ++k) {
    if (k % n == 0) hint = curve.snaxels[i].point.face;
    const double offset = (k < n ? 1.0 : -1.0) * (k % n + 1) * spacing_;
    const ClosestPoint q = surface_.closest_near(here + offset * inward, hint);
    hint = q.point.face;
    const double p = interpolate(mesh_, planarity_, q.point);
    if (p > best) best = p, pull.towards = q.position - here;
  }
  pull.strength = (p_here - best) * (p_here - best);
  return pull;
}

void AttractionEnergy::begin_pass(const SnakeCurve& curve, std::span<const SnaxelFrame> frames) {
  // The samples' closest-point queries are most of the contour optimisation's time; every
  // snaxel's are independent.
  pulls_.assign(curve.size(), Pull{});
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 16)
  for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(curve.size()); ++i) {
    errors.run([&] {
      const Vec3& inward = frames[std::size_t(i)].inward;
      if (inward.squaredNorm() > 0) pulls_[std::size_t(i)] = pull(curve, std::size_t(i), inward);
    });
  }
  errors.rethrow();
}

void AttractionEnergy::begin_snaxel(const SnaxelContext& at) {
  if (pulls_.size() != at.curve.size()) pulls_.assign(at.curve.size(), Pull{});  // no pass begun
  if (pulls_[at.index].inward != at.inward) pulls_[at.index] = pull(at.curve, at.index, at.inward);
}

double AttractionEnergy::energy(const SnaxelContext& at, const ClosestPoint& candidate) const {
  const Pull& pull = pulls_[at.index];
  const Vec3 move = candidate.position - at.curve.position(at.index);
  return move.dot(pull.towards) > 0 ? -pull.strength : 0.0;
}

VertexData<double> classification_energy(const SurfaceMesh& mesh, std::span<const int> labels) {
  if (labels.size() != mesh.n_vertices()) {
    throw InvalidInput(fmt::format("{} classification labels for a mesh of {} vertices",
                                   labels.size(), mesh.n_vertices()));
  }
  VertexData<double> field(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) {
    const int label = labels[v.idx()];
    if (label != 0 && label != 1) {
      throw InvalidInput(
          fmt::format("classification label {} of vertex {} is not 0 or 1", label, v.idx()));
    }
    field[v] = label ? 0.5 : -0.5;
  }
  return field;
}

}  // namespace reliefseg
