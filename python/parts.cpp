// The feature-sensitive remeshing, the part segmentation and its scores in Python.

#include <pybind11/stl.h>

#include "python_support.h"
#include "reliefseg/eval/part_scores.h"
#include "reliefseg/parts/fs_hierarchy.h"
#include "reliefseg/parts/partition.h"
#include "reports.h"

namespace reliefseg::python {

namespace {

std::vector<int> face_labels(const py::array_t<int, py::array::c_style | py::array::forcecast>& a,
                             const Mesh& mesh, std::string_view what) {
  if (a.ndim() != 1 || std::size_t(a.size()) != mesh.built.mesh.n_faces()) {
    throw InvalidInput(
        fmt::format("{}: expected one label per face ({})", what, mesh.built.mesh.n_faces()));
  }
  return std::vector<int>(a.data(), a.data() + a.size());
}

py::list remesh(const Mesh& mesh, std::size_t faces, int levels, double sensitivity) {
  const SurfaceMesh& input = mesh.built.mesh;
  FsHierarchy hierarchy = without_gil([&] {
    check_hierarchy_faces(input.n_faces(), faces, levels);
    const FsRemeshing coarsest =
        fs_remesh(input, {.target_faces = faces, .embedding = {.sensitivity = sensitivity}});
    return fs_hierarchy(input, coarsest, {.levels = levels});
  });
  py::list out;
  for (FsLevel& level : hierarchy.levels) {
    py::dict d;
    d["mesh"] = as_mesh(std::move(level.mesh.mesh));
    d["to_input"] = to_numpy(std::move(level.input_face));
    d["input_to_level"] = to_numpy(std::move(level.face_of_input));
    d["parents"] = to_numpy(std::move(level.parent));
    out.append(d);
  }
  return out;
}

py::dict partition_mesh(const Mesh& mesh, std::size_t k, int levels,
                        const std::optional<std::pair<double, double>>& weights, std::uint64_t seed,
                        const py::object& progress) {
  PartitionOptions options{.k = k, .levels = levels};
  if (weights) {
    const auto [c1, c2] = *weights;
    if (!(c1 >= 0) || !(c2 >= 0) || !(c1 + c2 <= 1)) {
      throw InvalidInput("weights: needs c1, c2 >= 0 with c1 + c2 <= 1");
    }
    options.distance.geodesic_weight = c1;
    options.distance.curvature_weight = c2;
  }
  options.kmeans.seed = seed;
  if (k > options.coarse_faces) {
    throw InvalidInput(fmt::format("k {} is more regions than the coarsest level's {} faces", k,
                                   options.coarse_faces));
  }
  options.progress = progress_from_python(progress);
  PartitionResult r = without_gil([&] { return partition(mesh.built.mesh, options); });
  py::dict d;
  std::size_t leaves = 0;
  for (const PartRegion& region : r.regions) leaves += region.children.empty();
  d["parts"] = leaves;
  d["fs_level_faces"] = r.fs_level_faces;
  d["seconds"] = r.seconds.total;
  d["labels"] = to_numpy(std::move(r.labels));
  return d;
}

}  // namespace

void bind_parts(py::module_& m) {
  m.def("remesh", &remesh, py::arg("mesh"), py::kw_only(), py::arg("faces") = 10000,
        py::arg("levels") = 0, py::arg("sensitivity") = 0.05,
        R"(Feature-sensitive isotropic remeshing (paper 001 §3-4).

As `reliefseg remesh`: about `faces` triangles, then `levels` finer levels by subdivision;
sensitivity is w. Returns a list of levels (reliefseg.Level), coarsest first: mesh, to_input (per
face, the input face it lies on), input_to_level (per input face, its face on the level),
parents (per face, its face on the level before; empty on the coarsest).)");
  m.def("partition", &partition_mesh, py::arg("mesh"), py::kw_only(), py::arg("k") = 0,
        py::arg("levels") = 1, py::arg("weights") = py::none(), py::arg("seed") = 1,
        py::arg("progress") = py::none(),
        R"(Hierarchical k-means segmentation into parts (paper 001 §5).

As `reliefseg partition`: k parts (0: chosen automatically), `levels` levels, weights (c1, c2)
of the geodesic and curvature terms. Returns a reliefseg.Partition: labels (part per face), parts,
fs_level_faces, seconds.)");
  m.def(
      "score_parts",
      [](const Mesh& mesh,
         const py::array_t<int, py::array::c_style | py::array::forcecast>& labels,
         const py::list& truths) {
        const std::vector<int> predicted = face_labels(labels, mesh, "labels");
        std::vector<PartScores> each;
        py::list per_truth;
        for (const py::handle t : truths) {
          const std::vector<int> truth = face_labels(t.cast<py::array_t<int>>(), mesh, "truth");
          each.push_back(compare_segmentations(mesh.built.mesh, predicted, truth));
          per_truth.append(to_python(nlohmann::json(each.back())));
        }
        if (each.empty()) throw InvalidInput("truths: give at least one segmentation");
        py::dict d;
        d["average"] = to_python(nlohmann::json(average(each)));
        d["per_truth"] = per_truth;
        return d;
      },
      py::arg("mesh"), py::arg("labels"), py::arg("truths"),
      R"(Per-face parts against human segmentations (the Princeton benchmark's measures).

As `reliefseg score-parts --json`: a dict with average and per_truth, each of cut_discrepancy
(None without cuts), hamming, hamming_rm, hamming_rf, rand_index (1 - Rand), gce, lce.)");
}

}  // namespace reliefseg::python
