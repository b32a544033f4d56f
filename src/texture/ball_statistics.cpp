#include "reliefseg/texture/ball_statistics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

double BallMoments::variance() const {
  if (count == 0) return 0;
  const double m = sum / count;
  return std::max(0.0, sum_sq / count - m * m);
}

BallHistograms::BallHistograms(int bins)
    : bins_(bins), histogram_(std::size_t(bins), 0), cooccurrence_(std::size_t(bins * bins), 0) {}

void BallHistograms::reset() {
  for (int b : touched_bins_) histogram_[std::size_t(b)] = 0;
  for (int c : touched_cells_) cooccurrence_[std::size_t(c)] = 0;
  touched_bins_.clear();
  touched_cells_.clear();
  n_ = pairs_ = 0;
}

void BallHistograms::add(int bin, int partner_bin) {
  ++n_;
  if (histogram_[std::size_t(bin)]++ == 0) touched_bins_.push_back(bin);
  if (partner_bin < 0) return;
  ++pairs_;
  const int cell = bin * bins_ + partner_bin;
  if (cooccurrence_[std::size_t(cell)]++ == 0) touched_cells_.push_back(cell);
}

double BallHistograms::value(Measure measure) const {
  assert(measure >= Measure::Energy);
  if (n_ == 0) return 0;
  if (measure != Measure::Energy && measure != Measure::Entropy) return second_order(measure);
  double energy = 0, entropy = 0;
  for (int b : touched_bins_) {
    const double p = double(histogram_[std::size_t(b)]) / n_;
    energy += p * p;
    entropy -= p * std::log2(p);
  }
  return measure == Measure::Energy ? energy : entropy;
}

double BallHistograms::second_order(Measure measure) const {
  if (pairs_ == 0) return 0;
  double result = 0;
  for (int cell : touched_cells_) {
    const double p = double(cooccurrence_[std::size_t(cell)]) / pairs_;
    const int i = cell / bins_, j = cell % bins_;
    switch (measure) {
      case Measure::CoEnergy:
        result += p * p;
        break;
      case Measure::CoEntropy:
        result -= p * std::log2(p);
        break;
      case Measure::Contrast:
        result += double((i - j) * (i - j)) * p;
        break;
      default:
        result += p / (1.0 + double((i - j) * (i - j)));
        break;
    }
  }
  return result;
}

}  // namespace reliefseg
