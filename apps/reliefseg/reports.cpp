#include "reports.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "enum_names.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/topology.h"

namespace reliefseg {

void to_json(nlohmann::json& j, const ConfusionMatrix& c) {
  j = {{"true_relief", c.true_relief},
       {"false_relief", c.false_relief},
       {"false_background", c.false_background},
       {"true_background", c.true_background}};
}

void to_json(nlohmann::json& j, const FeatureId& id) {
  j = {{"id", id.index()}, {"name", id.name()}, {"description", id.description()}};
}

void to_json(nlohmann::json& j, const EvolutionReport& r) {
  j = {{"iterations", r.iterations},
       {"converged", r.converged},
       {"moves", r.moves},
       {"seconds", r.seconds}};
}

void to_json(nlohmann::json& j, const PartScores& s) {
  j = {{"cut_discrepancy",
        std::isnan(s.cut_discrepancy) ? nlohmann::json() : nlohmann::json(s.cut_discrepancy)},
       {"hamming", s.hamming},
       {"hamming_rm", s.hamming_rm},
       {"hamming_rf", s.hamming_rf},
       {"rand_index", s.rand_index},
       {"gce", s.gce},
       {"lce", s.lce}};
}

namespace cli {

nlohmann::json label_scores_json(const LabelScores& s) {
  return {{"kappa", s.kappa}, {"iou", s.iou}, {"accuracy", s.accuracy}, {"confusion", s.confusion}};
}

nlohmann::json boundary_distance_json(const BoundaryDistance& d, double unit) {
  const auto directed = [](const DirectedDistance& x) {
    return nlohmann::json{{"mean", x.mean}, {"p95", x.p95}};
  };
  return {{"unit", "mean edge length"},
          {"mean_edge_length", unit},
          {"predicted_to_truth", directed(d.predicted_to_truth)},
          {"truth_to_predicted", directed(d.truth_to_predicted)}};
}

std::vector<std::string> classification_problems(const ReliefClassification& r) {
  const double period = r.texture_period.period;
  if (!(period > 0) || r.radius >= 0.5 * period) return {};
  return {fmt::format(
      "r = {:.3g} is under half the texture period estimated on the background spots ({:.3g}): "
      "the features see only part of the texture's pattern (-r sets r)",
      r.radius, period)};
}

nlohmann::json classification_json(const ReliefClassification& r,
                                   const ClassificationOptions& options) {
  nlohmann::json trace = nlohmann::json::array();
  for (const SelectionStep& step : r.selection_trace) {
    trace.push_back({{"move", step.move},
                     {"feature", FeatureId::from_index(int(step.column)).name()},
                     {"kappa", step.kappa}});
  }
  nlohmann::json outliers = nlohmann::json::array();
  for (Vertex v : r.outliers) outliers.push_back(v.idx());
  nlohmann::json json = {
      {"relief_vertices", std::count(r.labels.begin(), r.labels.end(), 1)},
      {"radius", r.radius},
      {"texture_period",
       {{"period", r.texture_period.period},
        {"lag", r.texture_period.lag},
        {"peaked", r.texture_period.peaked},
        {"spots", r.texture_period.spots},
        {"pairs", r.texture_period.pairs}}},
      {"problems", classification_problems(r)},
      {"balls", options.texture.neighbourhood},
      {"selection", options.strategy},
      {"features", r.features},
      {"svm",
       {{"kernel", "rbf"},
        {"c", r.svm.c},
        {"gamma", r.svm.gamma},
        {"tuning", options.tuning},
        {"support_vectors", r.support_vectors}}},
      {"training",
       {{"spot_vertices", r.spot_vertices},
        {"relief_vertices", r.relief_samples},
        {"background_vertices", r.background_samples},
        {"search_samples", r.search_samples},
        {"folds", options.folds},
        {"seed", options.seed}}},
      {"regions", options.regions},
      {"region_gap", options.region_gap},
      {"kappa", {{"training", r.training_kappa}, {"cross_validation", r.cv_kappa}}},
      {"confusion", {{"training", r.training_confusion}, {"cross_validation", r.cv_confusion}}},
      {"outliers", outliers},
      {"seconds",
       {{"training_features", r.seconds.training_features},
        {"selection", r.seconds.selection},
        {"training", r.seconds.training},
        {"mesh_features", r.seconds.mesh_features},
        {"prediction", r.seconds.prediction}}}};
  if (!trace.empty()) json["sffs_trace"] = trace;
  if (!r.feature_kappas.empty()) json["feature_kappas"] = r.feature_kappas;
  return json;
}

namespace {

nlohmann::json smoothing_json(const SmoothedCoarseOptions& options, const SmoothedBoundary& s) {
  nlohmann::json retries = nlohmann::json::array();
  for (const SmoothingAttempt& a : s.retries) {
    retries.push_back({{"radius", a.radius},
                       {"iterations", a.smoothing_iterations},
                       {"failure_reason", a.failure.reason},
                       {"failure", a.failure.message}});
  }
  return {{"scheme", name_of(options.scheme)},
          {"radius", s.radius},
          {"iterations", s.smoothing_iterations},
          {"step_support", s.step_support},
          {"step_height", s.step.height},
          {"texture_height", s.step.texture},
          {"smoothed_phase", nlohmann::json(s.boundary.coarse_reports)},
          {"failure", s.failure ? s.failure->message : ""},
          {"retries", retries},
          {"seconds", {{"smoothing", s.smoothing_seconds}}}};
}

}  // namespace

nlohmann::json extraction_json(const ReliefExtraction& x, const ExtractionOptions& options,
                               std::size_t vertices, bool spots_given) {
  const ReliefBoundary& b = x.boundary;
  nlohmann::json problems = nlohmann::json::array();
  if (!x.failure && x.relief_components != x.expected_components) {
    problems.push_back(fmt::format("the relief region has {} connected parts, {} expected",
                                   x.relief_components, x.expected_components));
  }
  // Nothing checks which side of an open contour the relief lies on but the spots: across a
  // lone contour, the other side of a band holds the background beyond its far edge. Without
  // them only two contours' disagreeing sides are refused (`sides disagree`): a band whose two
  // contours both took the wrong side gives a consistent wrong region (docs/smoothing.md).
  const auto open = std::count_if(b.final.begin(), b.final.end(),
                                  [](const Contour& c) { return !c.curve.closed; });
  if (!x.failure && !spots_given && open == 1 && b.final.size() == 1) {
    problems.push_back(
        "one open contour and no training spots: the relief is taken to run from it to the "
        "mesh's border; a band needs a contour along each edge, and spots would check the side");
  } else if (!x.failure && !spots_given && open > 0) {
    problems.push_back(
        "open contours and no training spots: nothing checks which side of them the relief "
        "lies on, only that their sides agree (spots would)");
  }
  for (const std::size_t k : x.collapsed_holes) {
    problems.push_back(
        fmt::format("contour {} (in a hole) collapsed: the hole is part of the "
                    "relief region",
                    k));
  }
  if (x.classification) {
    for (const std::string& p : classification_problems(*x.classification)) problems.push_back(p);
  }
  for (std::size_t i = 0; i < b.optimisation_reports.size(); ++i) {
    if (!b.coarse_reports[i].converged || !b.optimisation_reports[i].converged) {
      problems.push_back(fmt::format("contour {} did not converge", i));
    }
    if (b.wall.changed[i] && !b.wall.reports[i].converged) {
      problems.push_back(fmt::format("contour {} did not settle on the relief's wall", i));
    }
  }
  nlohmann::json json = {{"method_requested", name_of(options.method)},
                         {"method", !x.failure ? name_of(x.method) : "none"},
                         {"vertices", vertices},
                         {"relief_height", b.relief_height},
                         {"relief_height_estimated", b.height_estimated},
                         {"relief_side", x.against_normals ? "against normals" : "normals"},
                         {"coarse", nlohmann::json(b.coarse_reports)},
                         {"optimisation", nlohmann::json(b.optimisation_reports)},
                         {"foot",
                          {{"max_shift", options.boundary.foot.max_shift},
                           {"shift", b.foot.shift},
                           {"onset", b.foot.onset},
                           {"profile_bins", b.foot.profile_bins}}},
                         {"wall",
                          {{"reach", options.boundary.optimisation.wall.reach},
                           {"snaxels", b.wall.snaxels},
                           {"off_wall", b.wall.off_wall},
                           {"moved", b.wall.moved}}},
                         {"problems", problems},
                         {"seconds",
                          {{"coarse", b.coarse_seconds},
                           {"optimisation", b.optimisation_seconds},
                           {"region_and_cut", x.region_seconds}}}};
  if (x.failure) {
    json["failure"] = x.failure->message;
    json["failure_reason"] = x.failure->reason;
  }
  if (x.fallback) {
    json["fallback"] = x.fallback->message;
    json["fallback_reason"] = x.fallback->reason;
  }
  if (!x.failure) {
    json["relief_vertices"] = std::count(x.labels.begin(), x.labels.end(), 1);
    json["relief_components"] = x.relief_components;
    json["speck_vertices"] = x.speck_vertices;
    json["relief_faces"] = x.cut.relief.mesh.n_faces();
    json["background_faces"] = x.cut.background.mesh.n_faces();
  }
  if (x.classification) {
    ClassificationOptions used = options.classification;
    used.texture.radius = options.boundary.texture_radius;
    json["classification"] = classification_json(*x.classification, used);
  }
  if (x.smoothing) json["smoothing"] = smoothing_json(options.smoothed, *x.smoothing);
  return json;
}

nlohmann::json proxy_json(const ProxyUse& proxy) {
  nlohmann::json j = {
      {"used", proxy.mesh.has_value()},
      {"texture_period", proxy.period.period},
      {"texture_period_from", proxy.period_from},
      {"input_edge", proxy.input_edge},
      {"seconds", {{"period", proxy.period_seconds}, {"remeshing", proxy.remeshing_seconds}}}};
  if (proxy.mesh) {
    j["seconds"]["carry_back"] = proxy.carry_seconds;
    j["edge"] = proxy.edge;
    j["vertices"] = proxy.mesh->n_vertices();
    j["faces"] = proxy.mesh->n_faces();
  } else {
    j["reason"] = proxy.reason;
  }
  return j;
}

nlohmann::json mesh_json(const BuiltMesh& built) {
  const SurfaceMesh& mesh = built.mesh;
  const MeshReport& r = built.report;
  const Components components = connected_components(mesh);
  std::vector<std::size_t> loop_sizes;
  for (const auto& loop : boundary_loops(mesh)) loop_sizes.push_back(loop.size());
  const Eigen::AlignedBox3d box = bounding_box(mesh);
  auto point = [](const Vec3& p) { return std::vector<double>{p[0], p[1], p[2]}; };
  nlohmann::json j;
  j["vertices"] = mesh.n_vertices();
  j["faces"] = mesh.n_faces();
  j["edges"] = mesh.n_edges();
  j["components"] = components.count;
  j["boundary_loops"] = loop_sizes.size();
  j["boundary_loop_sizes"] = loop_sizes;
  const long chi = long(mesh.n_vertices()) - long(mesh.n_edges()) + long(mesh.n_faces());
  j["euler_characteristic"] = chi;
  // chi = 2C - B - 2g, summed over the components (isolated vertices count as spheres' points).
  const long isolated = long(r.isolated_vertices);
  j["genus"] =
      (2 * (long(components.count) - isolated) - long(loop_sizes.size()) - (chi - isolated)) / 2;
  j["mean_edge_length"] = mean_edge_length(mesh);
  if (!box.isEmpty()) {
    j["bounding_box"] = {
        {"min", point(box.min())}, {"max", point(box.max())}, {"diagonal", box.diagonal().norm()}};
  }
  j["input"] = {{"vertices", r.input_vertices},
                {"faces", r.input_faces},
                {"triangulated_polygons", r.triangulated_polygons},
                {"welded_corners", r.welded_corners}};
  j["manifold"] = r.is_manifold();
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["inconsistent_edges"] = r.inconsistent_edges;
  j["non_manifold_vertices"] = r.non_manifold_vertices;
  j["added_vertices"] = r.added_vertices;
  j["degenerate_faces"] = r.degenerate_faces;
  j["isolated_vertices"] = r.isolated_vertices;
  return j;
}

std::vector<Rgb> relief_colours(std::span<const int> labels) {
  std::vector<Rgb> colours(labels.size());
  for (std::size_t i = 0; i < colours.size(); ++i) {
    colours[i] = labels[i] ? Rgb{230, 140, 40} : Rgb{170, 170, 170};
  }
  return colours;
}

nlohmann::json distortion_json(const FlatteningDistortion& d) {
  return {{"area_p5", d.area_p5},
          {"area_p95", d.area_p95},
          {"conformal_mean", d.conformal_mean},
          {"conformal_max", d.conformal_max}};
}

}  // namespace cli
}  // namespace reliefseg
