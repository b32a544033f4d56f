#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/label_io.h"
#include "reliefseg/eval/part_scores.h"
#include "reports.h"

namespace reliefseg::cli {

namespace {

struct ScorePartsOptions {
  std::string mesh, labels;
  std::vector<std::string> truths;
  bool json = false;
};

}  // namespace

void register_score_parts(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<ScorePartsOptions>();
  CLI::App* command = app.add_subcommand(
      "score-parts",
      "Princeton Segmentation Benchmark metrics of a per-face segmentation against "
      "one or more true ones (cut discrepancy, Hamming Rm/Rf, 1 - Rand index, GCE, "
      "LCE), averaged over the truths");
  command->add_option("MESH", options->mesh, "the mesh the segmentations label")->required();
  command
      ->add_option("--labels", options->labels,
                   "predicted segmentation: one segment id per face (.seg)")
      ->required();
  command->add_option("--truth", options->truths, "a true segmentation (.seg); repeat for several")
      ->required();
  command->add_flag("--json", options->json, "print JSON");
  command->callback([options] {
    const BuiltMesh built = read_mesh(options->mesh);
    // One label per face of the file, as partition writes them: a polygon's label goes to each
    // of its triangles (the metrics weigh faces by area, so this scores the polygon).
    const auto per_triangle = [&](const std::string& path) {
      const std::vector<int> labels = read_labels(path);
      if (labels.size() != built.report.input_faces) {
        throw InvalidInput(fmt::format("{}: {} labels for the {} faces of {}", path, labels.size(),
                                       built.report.input_faces, options->mesh));
      }
      std::vector<int> out(built.mesh.n_faces());
      for (std::size_t t = 0; t < out.size(); ++t) out[t] = labels[built.input_face[t]];
      return out;
    };
    const std::vector<int> predicted = per_triangle(options->labels);
    std::vector<PartScores> scores;
    nlohmann::json per_truth = nlohmann::json::array();
    for (const std::string& truth : options->truths) {
      scores.push_back(compare_segmentations(built.mesh, predicted, per_triangle(truth)));
      per_truth.push_back(scores.back());
      per_truth.back()["truth"] = truth;
    }
    const PartScores mean = average(scores);
    if (options->json) {
      return fmt::print("{}\n",
                        nlohmann::json{{"average", mean}, {"per_truth", per_truth}}.dump(2));
    }
    fmt::print("averaged over {} true segmentations:\n", scores.size());
    fmt::print(
        "  cut discrepancy   {:.4f}\n  hamming           {:.4f} (Rm {:.4f}, Rf {:.4f})\n"
        "  1 - rand index    {:.4f}\n  GCE               {:.4f}\n  LCE               {:.4f}\n",
        mean.cut_discrepancy, mean.hamming, mean.hamming_rm, mean.hamming_rf, mean.rand_index,
        mean.gce, mean.lce);
  });
}

}  // namespace reliefseg::cli
