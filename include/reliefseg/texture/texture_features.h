#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reliefseg/texture/local_properties.h"
#include "reliefseg/texture/neighbourhoods.h"

namespace reliefseg {

/// The nine measures of paper 000 §4.1, in the row order of its Table 2.
enum class Measure {
  Integral = 0,  ///< the property estimated over the ball instead of the 1-ring
  Mean,          ///< eq. 4
  Variance,      ///< eq. 5
  Energy,        ///< eq. 6: sum of squared histogram probabilities
  Entropy,       ///< eq. 7: -sum H log2 H
  CoEnergy,      ///< eq. 9, co-occurrence probabilities
  CoEntropy,     ///< eq. 10 with the standard sign: -sum C log2 C
  Contrast,      ///< eq. 11
  Homogeneity,   ///< eq. 12
};
inline constexpr int kMeasureCount = 9;
inline constexpr int kFeatureCount = 81;

/// One of the 81 features: Table 2's row (measure) and column (property x ball). Balls 0, 1, 2
/// have radius r/4, r/2, r (the paper's Ball-1, -2, -3). Its id is 9 (row - 1) + (column - 1),
/// its name F_ij as in the paper (F_69: 2nd-order energy of normal difference on ball r).
struct FeatureId {
  Measure measure = Measure::Integral;
  LocalProperty property = LocalProperty::Planarity;
  int ball = 0;

  int index() const { return 9 * int(measure) + 3 * int(property) + ball; }
  static FeatureId from_index(int index);
  std::string name() const;         ///< "F_ij"
  std::string description() const;  ///< e.g. "2nd-order entropy of normal difference, ball r"
  bool operator==(const FeatureId&) const = default;
};

/// All 81 features in id order.
std::vector<FeatureId> all_features();
/// "all", or a comma-separated list of ids (0-80) and names (F_11-F_99).
/// \throw InvalidInput naming the entry that is neither.
std::vector<FeatureId> parse_features(std::string_view list);

struct TextureFeatureOptions {
  double radius = 0;  ///< largest ball radius r in model units; 0 = default_texture_radius
  int bins = 32;      ///< histogram bins B (eq. 3)
  Neighbourhood neighbourhood = Neighbourhood::Geodesic;
  std::vector<FeatureId> features;  ///< empty = all 81
};

/// The texture radius r where none is given, in mean edge lengths.
inline constexpr double kDefaultRadiusEdges = 8;
/// kDefaultRadiusEdges mean edge lengths of the connected components holding `near` (of the
/// whole mesh when `near` is empty: core/geometry.h mean_edge_length).
double default_texture_radius(const SurfaceMesh& mesh, std::span<const Vertex> near = {});

/// Values of the requested features at the requested vertices.
struct FeatureMatrix {
  std::vector<FeatureId> features;
  std::vector<Vertex> vertices;
  Eigen::MatrixXd values;  ///< #vertices by #features
  double radius = 0;       ///< the r used
};

/// Multi-scale texture features (paper 000 §4.1, eqs. 1-12): for each property and ball the
/// integral property, first-order statistics of the ball's values and 32-bin histogram, and
/// second-order statistics of the co-occurrence of each ball vertex's bin with its partner's
/// (the 1-ring neighbour nearest to a displacement d along the bounding-box diagonal, |d| =
/// mean edge length), as probabilities. Property values are binned linearly between their 1st
/// and 99th percentiles (values outside fall in the end bins). The bins, d and the default
/// radius are those of each vertex's connected component (the paper's model is one), so that a
/// distant part of the scan changes no vertex's features. One ball traversal per vertex serves
/// all three radii; vertices run in parallel (OpenMP).
/// \throw InvalidInput for a mesh without faces, a non-positive radius or bin count, or a vertex
///        out of range.
FeatureMatrix texture_features(const SurfaceMesh& mesh, const TextureFeatureOptions& options,
                               std::span<const Vertex> at);

/// The same at every vertex.
FeatureMatrix texture_features(const SurfaceMesh& mesh, const TextureFeatureOptions& options = {});

}  // namespace reliefseg
