#pragma once

#include <vector>

#include "reliefseg/core/annotations.h"

namespace reliefseg {

struct DirectedDistance {
  double mean = 0;
  double p95 = 0;  ///< 95th percentile
};

/// Distances between two boundaries, both directions, in the unit given.
struct BoundaryDistance {
  DirectedDistance predicted_to_truth;
  DirectedDistance truth_to_predicted;
};

/// Samples both curve sets every `spacing` along their arcs and measures each sample's distance
/// to the nearest point of the other set's segments. Distances are divided by `unit` (e.g. the
/// mean edge length). \throw InvalidInput if either set is empty, spacing/unit are not positive,
///        or a set would take more than 10^7 samples.
BoundaryDistance boundary_distance(const std::vector<Curve>& predicted,
                                   const std::vector<Curve>& truth, double spacing, double unit);

}  // namespace reliefseg
