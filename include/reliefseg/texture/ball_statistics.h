#pragma once

#include <vector>

namespace reliefseg {

enum class Measure;

/// Count, sum and sum of squares of a property's values over a ball: its mean and variance
/// (paper 000 §4.1.2, eqs. 4-5).
struct BallMoments {
  double count = 0, sum = 0, sum_sq = 0;

  void add(double value) {
    ++count;
    sum += value;
    sum_sq += value * value;
  }
  /// 0 for an empty ball.
  double mean() const { return count > 0 ? sum / count : 0; }
  /// E[x^2] - E[x]^2, at least 0 (against rounding); 0 for an empty ball.
  double variance() const;
};

/// The histogram measures of one property over a ball that grows one vertex at a time (paper
/// 000 §4.1.2), so the three nested balls are measured in one pass. Each added vertex brings its
/// value's bin and its co-occurrence partner's bin.
class BallHistograms {
 public:
  explicit BallHistograms(int bins);

  void reset();
  /// Adds a vertex; partner_bin < 0 when it has no partner (no co-occurrence pair).
  void add(int bin, int partner_bin);

  /// Energy sum H^2 and entropy -sum H log2 H of the histogram probabilities H (eqs. 3, 6-7);
  /// on the co-occurrence probabilities C = counts / pairs: energy sum C^2, entropy
  /// -sum C log2 C, contrast sum (i - j)^2 C and homogeneity sum C / (1 + (i - j)^2)
  /// (eqs. 8-12). 0 for an empty ball, and second-order measures are 0 without pairs.
  /// \pre `measure` is one of these six (Energy to Homogeneity).
  double value(Measure measure) const;

 private:
  double second_order(Measure measure) const;

  int bins_;
  std::vector<int> histogram_, cooccurrence_;
  std::vector<int> touched_bins_, touched_cells_;
  double n_ = 0, pairs_ = 0;
};

}  // namespace reliefseg
