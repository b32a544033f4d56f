#pragma once

#include <string>
#include <vector>

#include "reliefseg/relief/cut_mesh.h"
#include "reliefseg/relief/relief_boundary.h"
#include "reliefseg/relief/relief_classification.h"

namespace reliefseg {

struct ExtractionOptions {
  ClassificationOptions classification;
  ReliefBoundaryOptions boundary;
};

/// The relief cut out of its scan by the classification approach (paper 000 §4).
struct ReliefExtraction {
  ReliefClassification classification;
  ReliefBoundary boundary;
  std::vector<int> labels;            ///< per vertex: 1 = inside the relief region
  CutMeshes cut;                      ///< the mesh cut along the final contours
  std::size_t relief_components = 0;  ///< connected parts of the relief region (1 expected)
  double region_seconds = 0;          ///< the region and the cut
};

/// Classifies the vertices from the spots (relief/relief_classification.h), moves each initial
/// contour to the relief boundary (relief/relief_boundary.h), takes the region the final
/// contours bound (relief/contour_region.h) and cuts the mesh along them (relief/cut_mesh.h).
/// \throw InvalidInput as those, or if the region is empty (the contours collapsed) or is the
///        whole mesh.
ReliefExtraction extract_relief(const SurfaceMesh& mesh, const SpotVertices& spots,
                                const std::vector<Curve>& contours,
                                const ExtractionOptions& options = {});

}  // namespace reliefseg
