#include "reliefseg/texture/ball_statistics.h"

#include <algorithm>
#include <cmath>

#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

BallStatistics::BallStatistics(int bins, bool histograms)
    : bins_(bins),
      histograms_(histograms),
      histogram_(histograms ? std::size_t(bins) : 0, 0),
      cooccurrence_(histograms ? std::size_t(bins * bins) : 0, 0) {}

void BallStatistics::reset() {
  for (int b : touched_bins_) histogram_[std::size_t(b)] = 0;
  for (int c : touched_cells_) cooccurrence_[std::size_t(c)] = 0;
  touched_bins_.clear();
  touched_cells_.clear();
  n_ = pairs_ = 0;
  sum_ = sum_sq_ = 0;
}

void BallStatistics::add(double value, int bin, int partner_bin) {
  ++n_;
  sum_ += value;
  sum_sq_ += value * value;
  if (!histograms_) return;
  if (histogram_[std::size_t(bin)]++ == 0) touched_bins_.push_back(bin);
  if (partner_bin < 0) return;
  ++pairs_;
  const int cell = bin * bins_ + partner_bin;
  if (cooccurrence_[std::size_t(cell)]++ == 0) touched_cells_.push_back(cell);
}

double BallStatistics::value(Measure measure) const {
  if (n_ == 0) return 0;
  switch (measure) {
    case Measure::Integral:
      return 0;
    case Measure::Mean:
      return sum_ / n_;
    case Measure::Variance:
      return std::max(0.0, sum_sq_ / n_ - (sum_ / n_) * (sum_ / n_));
    case Measure::Energy:
    case Measure::Entropy: {
      double energy = 0, entropy = 0;
      for (int b : touched_bins_) {
        const double p = double(histogram_[std::size_t(b)]) / n_;
        energy += p * p;
        entropy -= p * std::log2(p);
      }
      return measure == Measure::Energy ? energy : entropy;
    }
    default:
      return second_order(measure);
  }
}

double BallStatistics::second_order(Measure measure) const {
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
