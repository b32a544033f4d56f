#pragma once

#include <vector>

#include "reliefseg/relief/relief_classification.h"

namespace reliefseg {

/// Kappa of an SVM on each single feature (paper 000 Table 2), over the search sample
/// of the training vertices (ClassificationOptions::search_samples).
struct FeatureKappaTable {
  std::vector<double> cv_kappa;        ///< by feature id: k-fold cross-validated
  std::vector<double> training_kappa;  ///< by feature id: trained and scored on the sample
  double radius = 0;
  std::size_t relief_samples = 0, background_samples = 0, search_samples = 0;
};

/// The 81 single-feature kappas; `options.strategy` and `tuning` are not used.
/// \throw InvalidInput as classify_relief.
FeatureKappaTable feature_kappa_table(const SurfaceMesh& mesh, const SpotVertices& spots,
                                      const ClassificationOptions& options = {});

}  // namespace reliefseg
