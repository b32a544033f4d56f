#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "reliefseg/relief/classified_boundary.h"
#include "reliefseg/relief/cut_mesh.h"
#include "reliefseg/relief/relief_classification.h"
#include "reliefseg/relief/smoothed_boundary.h"

namespace reliefseg {

/// Which of paper 000's approaches finds the boundary.
enum class ExtractionMethod {
  Classify,  ///< §4: classification from training spots, then the two snake phases
  Smooth,    ///< §5: Laplacian smoothing, the smooth-background snake, optimisation
  Auto,      ///< smoothing first; the classification approach if smoothing's checks fail
};

struct ExtractionOptions {
  ExtractionMethod method = ExtractionMethod::Auto;
  /// What both approaches share: h, r (for the classifier too: its own texture.radius is
  /// not read), the contour optimisation and the move to the foot.
  BoundaryOptions boundary;
  /// The classifier (relief/relief_classification.h); its texture radius and progress are
  /// the ones here.
  ClassificationOptions classification;
  ClassifiedCoarseOptions classified;  ///< the classification approach's coarse phase
  SmoothedCoarseOptions smoothed;      ///< the smoothing approach's coarse phase and checks
  std::function<void(std::string_view stage)> progress;  ///< called as each stage starts
};

/// The relief cut out of its scan (paper 000's output), or why it could not be.
struct ReliefExtraction {
  ExtractionMethod method = ExtractionMethod::Classify;  ///< the approach that gave the result
  std::optional<Failure> failure;   ///< why there is no relief (nothing below is set)
  std::optional<Failure> fallback;  ///< Auto falling back on classification: why smoothing's
                                    ///< result was not used
  std::optional<ReliefClassification> classification;  ///< when the classification ran
  std::optional<SmoothedBoundary> smoothing;           ///< when the smoothing approach ran
  ReliefBoundary boundary;            ///< the boundary of the approach that gave the result
  std::vector<int> labels;            ///< per vertex: 1 = inside the relief region
  CutMeshes cut;                      ///< the mesh cut along the final contours
  std::size_t relief_components = 0;  ///< connected parts of the relief region
  /// One per closed contour round the relief (not those in its holes); one for open contours.
  std::size_t expected_components = 0;
  std::size_t speck_vertices = 0;  ///< vertices of specks moved to the side around them
  /// The final contours in holes that collapsed (relief/contour_region.h collapsed_holes):
  /// each such hole is part of the region (report.json `problems`).
  std::vector<std::size_t> collapsed_holes;
  /// The relief stands on the side opposite the faces' normals (an engraving, or a scan whose
  /// faces point inwards): it was found on the surface with its faces reversed.
  bool against_normals = false;
  double region_seconds = 0;  ///< the region and the cut
};

/// Finds the relief boundary by `options.method` and cuts the relief out: Classify classifies
/// the vertices from the spots (relief/relief_classification.h) and moves each initial
/// contour to the relief boundary (relief/classified_boundary.h); Smooth runs
/// relief/smoothed_boundary.h and, if its checks fail, returns the failure instead of a relief;
/// Auto runs Smooth and falls back on Classify when spots are given and Smooth's checks fail
/// or the region its optimised contours bound (before the move to the foot) has more
/// connected parts than expected_components. By classification, the final contours are then
/// checked as smoothing checks its own, for a relief step across them all along
/// (BoundaryOptions::max_stepless; a failure, not a relief, when it is missing). Final
/// contours that no longer nest as their sides say (misnested_contour, holes' contours that
/// collapsed left out) are a HoleOutside failure; a contour that runs over relief labels, a
/// ContourOnRelief failure (relief/classified_boundary.h); a region whose boundary runs for more
/// than 5 h farther than h from every contour (boundary_off_contours: the contours' sides
/// contradict each other), a SidesDisagree failure, on which Auto falls back on Classify.
/// Then the region the final contours bound (relief/contour_region.h) is cut out along them
/// (relief/cut_mesh.h), after moving specks (regions of either side under 10 vertices, left by
/// a contour's wiggle) to the side around them.
/// Every step measures heights along the faces' normals and takes the relief to stand above
/// the background. When the result is a region below the background (NotRaised: an engraving,
/// or faces oriented inwards) or smoothing's contours on no concave step (NoStep: such a relief
/// shows convex steps), the whole extraction runs again on the surface with its faces
/// reversed (core/mesh_builder.h reverse_orientation), where it stands raised, and that result
/// is returned, `against_normals` set, if it passes its checks; the cut is of the input mesh.
/// \throw InvalidInput as those, if Classify has no spots, or if the region is empty (the
///        contours collapsed) or is the whole mesh.
ReliefExtraction extract_relief(const SurfaceMesh& mesh, const std::optional<SpotVertices>& spots,
                                std::span<const Curve> contours,
                                const ExtractionOptions& options = {});

/// The end of extract_relief for contours found on another mesh of the same surface and
/// carried onto `mesh` (scan/proxy_extraction.h): cuts `mesh` along `result.boundary.final`,
/// whose snaxels lie on it (their sides those of the reversed surface when
/// `result.against_normals`), setting labels, cut, relief_components, expected_components,
/// speck_vertices and region_seconds; or, when the region has fewer connected parts than
/// contours round reliefs, a MissingParts failure and no cut.
/// \throw InvalidInput if the region is empty or the whole mesh.
void cut_relief_out(const SurfaceMesh& mesh, ReliefExtraction& result);

}  // namespace reliefseg
