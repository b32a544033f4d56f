#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "reliefseg/core/annotations.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/eval/boundary_distance.h"
#include "reliefseg/eval/label_scores.h"
#include "reports.h"

namespace reliefseg::cli {

namespace {

struct ScoreOptions {
  std::string truth, labels, mesh, truth_boundary, boundary;
  bool json = false;
};

/// Refuses a boundary point farther than kMaxSnapDistance mean edge lengths from the mesh.
void check_on_surface(const ClosestPointQuery& surface, const std::vector<Curve>& curves,
                      const std::string& file, double unit) {
  for (std::size_t c = 0; c < curves.size(); ++c) {
    for (std::size_t i = 0; i < curves[c].points.size(); ++i) {
      const Vec3& p = curves[c].points[i];
      const double off = (surface.closest(p).position - p).norm();
      if (!(off <= kMaxSnapDistance * unit)) {
        throw InvalidInput(fmt::format(
            "{}: point {} of curve {} lies {:.3g} from the mesh, more than {:g} mean edge "
            "lengths: it is not on this mesh",
            file, i, c, off, kMaxSnapDistance));
      }
    }
  }
}

/// Reads both label files (and with --mesh the boundaries), scores them and prints the scores.
void run(const ScoreOptions& options) {
  const std::vector<int> truth = read_labels(options.truth);
  const std::vector<int> labels = read_labels(options.labels);
  nlohmann::json j;
  if (!options.mesh.empty()) {
    const BuiltMesh built = read_mesh(options.mesh);
    if (truth.size() != built.mesh.n_vertices()) {
      throw InvalidInput(fmt::format("{}: {} labels for the {} vertices of {}", options.truth,
                                     truth.size(), built.mesh.n_vertices(), options.mesh));
    }
    if (!options.boundary.empty()) {
      const double unit = mean_edge_length(built.mesh);
      const ClosestPointQuery surface(built.mesh);
      const std::vector<Curve> predicted = read_curves(options.boundary);
      const std::vector<Curve> truth_curves = read_curves(options.truth_boundary);
      check_on_surface(surface, predicted, options.boundary, unit);
      check_on_surface(surface, truth_curves, options.truth_boundary, unit);
      const BoundaryDistance d = boundary_distance(predicted, truth_curves, 0.1 * unit, unit);
      j["boundary_distance"] = boundary_distance_json(d, unit);
    }
  }
  const LabelScores s = score_labels(truth, labels);
  const ConfusionMatrix& c = s.confusion;
  j.update(label_scores_json(s));
  if (options.json) return fmt::print("{}\n", j.dump(2));
  fmt::print("kappa     {:.4f}\nIoU       {:.4f}\naccuracy  {:.4f}\n", s.kappa, s.iou, s.accuracy);
  fmt::print("                   truth relief  truth background\n");
  fmt::print("predicted relief   {:>12}  {:>16}\n", c.true_relief, c.false_relief);
  fmt::print("predicted backgr.  {:>12}  {:>16}\n", c.false_background, c.true_background);
  if (j.contains("boundary_distance")) {
    const auto& d = j["boundary_distance"];
    fmt::print(
        "boundary distance (mean edge lengths): predicted->truth mean {:.3f} p95 {:.3f}; "
        "truth->predicted mean {:.3f} p95 {:.3f}\n",
        d["predicted_to_truth"]["mean"].get<double>(), d["predicted_to_truth"]["p95"].get<double>(),
        d["truth_to_predicted"]["mean"].get<double>(),
        d["truth_to_predicted"]["p95"].get<double>());
  }
}

}  // namespace

void register_score(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<ScoreOptions>();
  CLI::App* command = app.add_subcommand(
      "score",
      "Score relief labels against the truth: Cohen's kappa, IoU, confusion matrix and, "
      "with --mesh and both boundaries, the boundary distance in mean edge lengths");
  command->add_option("--truth", options->truth, "true labels, one 0/1 per vertex (gt_labels.txt)")
      ->required();
  command->add_option("--labels", options->labels, "predicted labels, one 0/1 per vertex")
      ->required();
  CLI::Option* mesh = command->add_option("--mesh", options->mesh,
                                          "the mesh (for edge lengths and boundary distances)");
  CLI::Option* truth_boundary = command->add_option("--truth-boundary", options->truth_boundary,
                                                    "true boundary curves (gt_boundary.json)");
  CLI::Option* boundary =
      command->add_option("--boundary", options->boundary, "predicted boundary curves");
  truth_boundary->needs(mesh)->needs(boundary);
  boundary->needs(mesh)->needs(truth_boundary);
  command->add_flag("--json", options->json, "print JSON");
  command->callback([options] { run(*options); });
}

}  // namespace reliefseg::cli
