// reliefseg's `partition` on the Princeton Segmentation Benchmark models of a folder laid out as
// ../shared/data/psb-dev (off/<id>.off, seg/<id>/<id>_<j>.seg, MANIFEST.csv), scored against
// every human segmentation with the benchmark's measures, k being the most common human segment
// count of each model (as the benchmark gives algorithms that need k), or with `--auto-k 1` the
// part count partition chooses itself (its --auto-k). Where Debian's
// libcgal-dev is installed, CGAL's shape-diameter segmentation (sdf_values and
// segmentation_from_sdf_values, default parameters, k clusters) runs on the same models in the
// same run. Prints a markdown table per model, then the mean per category and the averages.
//   reliefseg_psb DATA_DIR [--seed S] [--c1 X] [--c2 Y] [--eta E] [--c C] [--rings N]
//                 [-w W] [--faces N] [--texture-radius R] [--rounds R] [--auto-k 1] [--max-k K]
//                 [--skip-cgal 1]
// (the PartitionOptions they set are named in the option parsing below).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "reliefseg/core/io.h"
#include "reliefseg/eval/part_scores.h"
#include "reliefseg/eval/psb_dataset.h"
#include "reliefseg/parts/partition.h"

#ifdef RELIEFSEG_WITH_CGAL
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/mesh_segmentation.h>

#include "cgal_mesh.h"
#endif

namespace {

using namespace reliefseg;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

PartScores score(const SurfaceMesh& mesh, const std::vector<int>& labels,
                 const std::vector<std::vector<int>>& truths) {
  std::vector<PartScores> scores;
  for (const auto& t : truths) scores.push_back(compare_segmentations(mesh, labels, t));
  return average(scores);
}

#ifdef RELIEFSEG_WITH_CGAL
std::vector<int> cgal_sdf_segmentation(const SurfaceMesh& mesh, std::size_t k) {
  bench::CgalMesh out = bench::to_cgal(mesh);
  // SDF casts rays against the normals: they must point outwards.
  if (CGAL::is_closed(out) && !CGAL::Polygon_mesh_processing::is_outward_oriented(out)) {
    CGAL::Polygon_mesh_processing::reverse_face_orientations(out);
  }
  auto sdf = out.add_property_map<bench::CgalMesh::Face_index, double>("f:sdf").first;
  auto segment = out.add_property_map<bench::CgalMesh::Face_index, std::size_t>("f:seg").first;
  CGAL::sdf_values(out, sdf);
  CGAL::segmentation_from_sdf_values(out, sdf, segment, k);
  std::vector<int> labels;
  for (auto f : out.faces()) labels.push_back(int(segment[f]));
  return labels;
}
#endif

void print_row(const std::string& name, const PartScores& s, double seconds) {
  fmt::print("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} |\n", name,
             s.cut_discrepancy, s.hamming, s.rand_index, s.gce, s.lce, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    fmt::print(stderr,
               "usage: reliefseg_psb DATA_DIR [--seed S] [--c1 X] [--c2 Y] [--eta E] "
               "[--c C] [--rings N] [-w W] [--faces N] [--texture-radius R] "
               "[--rounds R] [--beta B] [--auto-k 1] [--max-k K] [--skip-cgal 1]\n");
    return 2;
  }
  const fs::path dir = argv[1];
  PartitionOptions options;
  [[maybe_unused]] bool skip_cgal = false;  // read only where CGAL is built in
  bool auto_k = false;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--seed") options.kmeans.seed = std::stoull(argv[i + 1]);
    if (flag == "--c1") options.distance.geodesic_weight = std::stod(argv[i + 1]);
    if (flag == "--c2") options.distance.curvature_weight = std::stod(argv[i + 1]);
    if (flag == "--faces") options.coarse_faces = std::stoul(argv[i + 1]);
    if (flag == "--eta") options.distance.convex_weight = std::stod(argv[i + 1]);
    if (flag == "--c") options.distance.sigmoid_threshold = std::stod(argv[i + 1]);
    if (flag == "--rings") options.distance.distortion.rings = std::stoi(argv[i + 1]);
    if (flag == "-w") options.embedding.sensitivity = std::stod(argv[i + 1]);
    if (flag == "--texture-radius") options.distance.texture_radius = std::stod(argv[i + 1]);
    if (flag == "--probes") options.kmeans.probes = std::stoul(argv[i + 1]);
    if (flag == "--max-k") options.kmeans.max_k = std::stoul(argv[i + 1]);
    if (flag == "--rounds") options.smoothing.rounds = std::stoi(argv[i + 1]);
    if (flag == "--beta") options.smoothing.bending_weight = std::stod(argv[i + 1]);
    if (flag == "--skip-cgal") skip_cgal = std::stoi(argv[i + 1]) != 0;
    if (flag == "--auto-k") auto_k = std::stoi(argv[i + 1]) != 0;
  }
  fmt::print("| model | method | cut discrepancy | Hamming | 1 - Rand | GCE | LCE | seconds |\n");
  fmt::print("|---|---|---|---|---|---|---|---|\n");
  std::vector<PartScores> ours, theirs;
  struct Category {
    std::vector<PartScores> scores;
    double seconds = 0;
  };
  std::map<std::string, Category> by_category;
  double total_seconds = 0;
  for (const PsbModel& model : read_psb_dataset(dir)) {
    const BuiltMesh built = read_mesh(model.mesh);
    const std::vector<std::vector<int>>& truths = model.truths;
    options.k = auto_k ? 0 : model.most_common_count();
    auto start = Clock::now();
    const PartitionResult result = partition(built.mesh, options);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const std::size_t k =
        std::size_t(*std::max_element(result.labels.begin(), result.labels.end())) + 1;
    const std::string name =
        fmt::format("{} {} (k={}{})", model.category, model.id, k,
                    auto_k ? fmt::format(", humans {}", model.most_common_count()) : "");
    ours.push_back(score(built.mesh, result.labels, truths));
    by_category[model.category].scores.push_back(ours.back());
    by_category[model.category].seconds += seconds;
    total_seconds += seconds;
    print_row(name + " | reliefseg", ours.back(), seconds);
#ifdef RELIEFSEG_WITH_CGAL
    if (skip_cgal) continue;
    start = Clock::now();
    const std::vector<int> sdf = cgal_sdf_segmentation(built.mesh, k);
    const double sdf_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    theirs.push_back(score(built.mesh, sdf, truths));
    print_row(name + " | CGAL SDF", theirs.back(), sdf_seconds);
#endif
  }
  // The seconds of these rows are the mean per model.
  for (const auto& [name, category] : by_category) {
    print_row(fmt::format("*{}* ({} models) | reliefseg", name, category.scores.size()),
              average(category.scores), category.seconds / double(category.scores.size()));
  }
  print_row("**average** | reliefseg", average(ours),
            ours.empty() ? 0.0 : total_seconds / double(ours.size()));
  if (!theirs.empty()) print_row("**average** | CGAL SDF", average(theirs), 0);
  return 0;
}
