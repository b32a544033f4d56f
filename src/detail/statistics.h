#pragma once

#include <algorithm>
#include <vector>

namespace reliefseg::detail {

/// The q-quantile (0-1) of non-empty `values`, which it reorders.
inline double quantile(std::vector<double>& values, double q) {
  const auto at = values.begin() + std::ptrdiff_t(q * double(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace reliefseg::detail
