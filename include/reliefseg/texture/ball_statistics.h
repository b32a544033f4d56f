#pragma once

#include <vector>

namespace reliefseg {

enum class Measure;

/// First- and second-order statistics of one property over a ball that grows one vertex at a
/// time (paper 000 §4.1.2), so the three nested balls are measured in one pass. Each added
/// vertex brings its value, its bin and its co-occurrence partner's bin.
class BallStatistics {
 public:
  /// Without `histograms` only the mean and variance are kept (the other measures give 0).
  explicit BallStatistics(int bins, bool histograms = true);

  void reset();
  /// Adds a vertex; partner_bin < 0 when it has no partner (no co-occurrence pair).
  void add(double value, int bin, int partner_bin);

  /// Mean and variance of the values (eqs. 4-5); energy sum H^2 and entropy -sum H log2 H of the
  /// histogram probabilities H (eqs. 3, 6-7); on the co-occurrence probabilities C = counts /
  /// pairs: energy sum C^2, entropy -sum C log2 C, contrast sum (i - j)^2 C and homogeneity
  /// sum C / (1 + (i - j)^2) (eqs. 8-12). Second-order measures are 0 without pairs.
  /// Measure::Integral is not a statistic and gives 0.
  double value(Measure measure) const;

 private:
  double second_order(Measure measure) const;

  int bins_;
  bool histograms_;
  std::vector<int> histogram_, cooccurrence_;
  std::vector<int> touched_bins_, touched_cells_;
  double n_ = 0, pairs_ = 0, sum_ = 0, sum_sq_ = 0;
};

}  // namespace reliefseg
