#pragma once

// The JSON shapes of the library's results that more than one subcommand reports.

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "reliefseg/core/io.h"
#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/eval/boundary_distance.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/eval/part_scores.h"
#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/reuse/conformal_flattening.h"
#include "reliefseg/scan/scan_proxy.h"
#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg {

void to_json(nlohmann::json& j, const ConfusionMatrix& c);
void to_json(nlohmann::json& j, const FeatureId& id);
void to_json(nlohmann::json& j, const EvolutionReport& r);
/// The Princeton benchmark's measures; a cut discrepancy that is NaN (no cut) as null.
void to_json(nlohmann::json& j, const PartScores& s);

namespace cli {

/// A classification as `classify` writes it in classification.json and `extract` in its
/// report (docs/formats.md): what was chosen, the kappas, the confusion matrices, the outlier
/// training vertices and the seconds per stage.
nlohmann::json classification_json(const ReliefClassification& r,
                                   const ClassificationOptions& options);

/// What a classification's own figures say against it: an r under half the texture period
/// estimated on the background spots (the balls see part of the texture's pattern; the
/// default r of 8 edges is 0.42 of the scenes' 4 mm period at 230k vertices, where
/// classification fails). In classification.json's `problems` and extract's.
std::vector<std::string> classification_problems(const ReliefClassification& r);

/// A mesh as `info --json` describes it (docs/formats.md), less the file name: counts,
/// components, boundary loops, genus, mean edge length, bounding box, the reader's report.
nlohmann::json mesh_json(const BuiltMesh& built);

/// An extraction as `extract` writes it in report.json (docs/formats.md), less what names the
/// inputs and the total seconds: the method, the snakes' reports, the foot and wall moves, the
/// problems (warnings of a result), the failure or fallback, the classification and smoothing.
/// `spots_given`: whether training spots were given (a lone open contour without them is a
/// problem).
nlohmann::json extraction_json(const ReliefExtraction& x, const ExtractionOptions& options,
                               std::size_t vertices, bool spots_given);

/// Whether an extraction or a classification ran on a proxy of the scan (scan/scan_proxy.h), as
/// report.json's and classification.json's `proxy`: the texture period measured, the edge lengths,
/// the proxy's size or why none was made, the seconds of remeshing and of carrying the result back.
nlohmann::json proxy_json(const ProxyUse& proxy);

/// A flattening's distortion as heightmap.json and transfer's report.json write it.
nlohmann::json distortion_json(const FlatteningDistortion& d);

/// Relief labels scored against the truth as `score --json` prints them: kappa, iou, accuracy,
/// confusion.
nlohmann::json label_scores_json(const LabelScores& s);

/// Boundary distances as `score --json` prints them, in mean edge lengths `unit`.
nlohmann::json boundary_distance_json(const BoundaryDistance& d, double unit);

/// Per-vertex colours of 0/1 relief labels: orange relief, grey background.
std::vector<Rgb> relief_colours(std::span<const int> labels);

}  // namespace cli
}  // namespace reliefseg
