// The mesh, its files, the synthetic scenes and the relief scores in Python.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cerrno>
#include <filesystem>

#include "python_support.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"
#include "reliefseg/eval/boundary_distance.h"
#include "reliefseg/eval/label_scores.h"
#include "reliefseg/synth/random_scene.h"
#include "reliefseg/synth/relief_scene.h"
#include "reports.h"

namespace reliefseg::python {

Mesh::Mesh(BuiltMesh b) : built(std::move(b)), faces(built.mesh.n_faces()) {
  for (Face f : built.mesh.faces()) {
    const auto [a, b2, c] = built.mesh.face_vertices(f);
    faces[f.idx()] = {std::int32_t(a.idx()), std::int32_t(b2.idx()), std::int32_t(c.idx())};
  }
}

py::object as_mesh(SurfaceMesh&& m) {
  const MeshReport report{.input_vertices = m.n_vertices(), .input_faces = m.n_faces()};
  return py::cast(Mesh(BuiltMesh{.mesh = std::move(m), .report = report}));
}

py::list curves_to_python(const std::vector<Curve>& curves) {
  py::list out;
  for (const Curve& c : curves) {
    std::vector<double> xyz;
    for (const Vec3& p : c.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    py::dict curve;
    curve["closed"] = c.closed;
    curve["points"] = to_numpy(std::move(xyz), {py::ssize_t(c.points.size()), 3});
    out.append(curve);
  }
  return out;
}

namespace {

bool is_path(const py::object& value) {
  return py::isinstance<py::str>(value) ||
         py::isinstance(value, py::module_::import("os").attr("PathLike"));
}

/// The text of a JSON value given as Python values (numpy arrays as lists).
std::string json_text(const py::object& value) {
  const py::object numpy_default = py::cpp_function([](const py::object& x) -> py::object {
    if (py::hasattr(x, "tolist")) return x.attr("tolist")();
    throw py::type_error("not JSON: " + std::string(py::str(x.get_type())));
  });
  return py::module_::import("json")
      .attr("dumps")(value, py::arg("default") = numpy_default)
      .cast<std::string>();
}

}  // namespace

TrainingSpots spots_from_python(const py::object& spots) {
  if (is_path(spots)) return read_spots(spots.cast<std::filesystem::path>());
  return parse_spots(json_text(spots), "spots");
}

std::vector<Curve> curves_from_python(const py::object& curves) {
  if (is_path(curves)) return read_curves(curves.cast<std::filesystem::path>());
  if (py::isinstance<py::dict>(curves)) return parse_curves(json_text(curves), "contours");
  py::list items;
  for (const py::handle item : curves) {
    if (py::isinstance<py::dict>(item)) {
      items.append(item);
    } else {  // an array of points: a closed curve
      py::dict curve;
      curve["closed"] = true;
      curve["points"] = item;
      items.append(curve);
    }
  }
  py::dict file;
  file["contours"] = items;
  return parse_curves(json_text(file), "contours");
}

namespace {

Mesh from_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& v,
                 const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& f,
                 const std::string& non_manifold) {
  if (v.ndim() != 2 || v.shape(1) != 3) throw InvalidInput("vertices: expected an (n, 3) array");
  if (f.ndim() != 2 || f.shape(1) != 3) throw InvalidInput("faces: expected an (m, 3) array");
  PolygonSoup soup;
  const auto vv = v.unchecked<2>();
  const auto ff = f.unchecked<2>();
  soup.points.resize(std::size_t(v.shape(0)));
  for (py::ssize_t i = 0; i < v.shape(0); ++i) soup.points[i] = Vec3(vv(i, 0), vv(i, 1), vv(i, 2));
  soup.indices.reserve(std::size_t(3 * f.shape(0)));
  for (py::ssize_t i = 0; i < f.shape(0); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (ff(i, k) < 0 || ff(i, k) >= v.shape(0)) {
        throw InvalidInput(fmt::format("faces: face {} has vertex {}, outside 0..{}", i, ff(i, k),
                                       v.shape(0) - 1));
      }
      soup.indices.push_back(Index(ff(i, k)));
    }
    soup.face_offsets.push_back(soup.indices.size());
  }
  return Mesh(build_mesh(
      std::move(soup), {.non_manifold = enum_from<NonManifoldPolicy>(non_manifold, "non_manifold"),
                        .source = "arrays"}));
}

Mesh read(const std::filesystem::path& path, const std::string& non_manifold, bool weld) {
  if (!std::filesystem::exists(path)) {
    PyErr_SetObject(PyExc_FileNotFoundError,
                    py::make_tuple(ENOENT, "No such file or directory", path.string()).ptr());
    throw py::error_already_set();
  }
  const ReadOptions options{
      .non_manifold = enum_from<NonManifoldPolicy>(non_manifold, "non_manifold"), .weld = weld};
  return Mesh(without_gil([&] { return read_mesh(path, options); }));
}

/// A scene of the catalogue or the random family, as a dict.
py::dict synth(const std::string& name, std::size_t vertices, std::uint64_t seed, double noise) {
  const bool random = name == "random";
  auto [scene, spec] = without_gil([&] {
    if (random) {
      RandomScene r = make_random_scene({.seed = seed, .vertices = vertices});
      return std::pair{std::move(r.scene), r.spec};
    }
    const SceneSpec& spec = find_scene(name);
    return std::pair{
        make_scene(spec, {.vertices = vertices ? vertices : 60000, .seed = seed, .noise = noise}),
        spec};
  });
  py::dict d;
  d["name"] = random ? fmt::format("random-{}", seed) : name;
  d["mesh"] = as_mesh(std::move(scene.mesh));
  d["labels"] = to_numpy(std::move(scene.labels));
  d["boundary"] = curves_to_python(scene.boundary);
  d["contours"] = curves_to_python(scene.contours);
  const auto spot_list = [](const std::vector<Spot>& spots) {
    py::list out;
    for (const Spot& s : spots) {
      py::dict spot;
      spot["center"] = py::make_tuple(s.center.x(), s.center.y(), s.center.z());
      spot["radius"] = s.radius;
      out.append(spot);
    }
    return out;
  };
  py::dict spots;
  spots["relief"] = spot_list(scene.spots.relief);
  spots["background"] = spot_list(scene.spots.background);
  d["spots"] = spots;
  d["relief_height"] = scene.relief_height;
  d["texture_period"] = spec.texture_period;
  d["mean_edge_length"] = scene.mean_edge_length;
  return d;
}

std::vector<int> int_labels(const py::array_t<int, py::array::c_style | py::array::forcecast>& a,
                            std::string_view what) {
  if (a.ndim() != 1) throw InvalidInput(fmt::format("{}: expected a 1-dimensional array", what));
  return std::vector<int>(a.data(), a.data() + a.size());
}

py::object score(const py::object& truth_in, const py::object& labels_in, const py::object& mesh,
                 const py::object& truth_boundary, const py::object& boundary) {
  const std::vector<int> truth = int_labels(truth_in, "truth");
  const std::vector<int> labels = int_labels(labels_in, "labels");
  if (truth.size() != labels.size()) {
    throw InvalidInput(
        fmt::format("labels: {} values against the truth's {}", labels.size(), truth.size()));
  }
  nlohmann::json j = cli::label_scores_json(score_labels(truth, labels));
  if (!mesh.is_none() && !truth_boundary.is_none() && !boundary.is_none()) {
    const SurfaceMesh& m = mesh.cast<const Mesh&>().built.mesh;
    const double unit = mean_edge_length(m);
    const std::vector<Curve> predicted = curves_from_python(boundary);
    const std::vector<Curve> truth_curves = curves_from_python(truth_boundary);
    const ClosestPointQuery surface(m);
    check_curves(surface, predicted);
    check_curves(surface, truth_curves);
    j["boundary_distance"] = cli::boundary_distance_json(
        boundary_distance(predicted, truth_curves, 0.1 * unit, unit), unit);
  }
  return to_python(j);
}

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<Mesh> mesh(m, "Mesh",
                        "A triangle mesh (halfedge, manifold after the reader's repairs).");
  mesh.attr("__module__") = "reliefseg";
  mesh.def_static("from_arrays", &from_arrays, py::arg("vertices"), py::arg("faces"),
                  py::arg("non_manifold") = "split",
                  "A mesh from an (n, 3) float array of positions and an (m, 3) int array of "
                  "triangles, validated as a file is (non_manifold: 'split' or 'refuse').")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            const Mesh& mesh = self.cast<const Mesh&>();
            const auto& p = mesh.built.mesh.positions().raw();
            py::array_t<double> a({py::ssize_t(p.size()), py::ssize_t(3)},
                                  p.empty() ? nullptr : p[0].data(), self);
            a.attr("setflags")(py::arg("write") = false);
            return a;
          },
          "(n, 3) float64 positions: a read-only view of the mesh's own memory.")
      .def_property_readonly(
          "faces",
          [](py::object self) {
            const Mesh& mesh = self.cast<const Mesh&>();
            py::array_t<std::int32_t> a({py::ssize_t(mesh.faces.size()), py::ssize_t(3)},
                                        mesh.faces.empty() ? nullptr : mesh.faces[0].data(), self);
            a.attr("setflags")(py::arg("write") = false);
            return a;
          },
          "(m, 3) int32 triangles: a read-only view of the mesh's own memory.")
      .def_property_readonly("n_vertices", [](const Mesh& m) { return m.built.mesh.n_vertices(); })
      .def_property_readonly("n_faces", [](const Mesh& m) { return m.built.mesh.n_faces(); })
      .def(
          "info", [](const Mesh& m) { return to_python(cli::mesh_json(m.built)); },
          "What `reliefseg info --json` prints, less the file name, as a dict.")
      .def(
          "write",
          [](const Mesh& m, const std::filesystem::path& path) {
            without_gil([&] { write_mesh(path, m.built.mesh); });
          },
          py::arg("path"), "Writes the mesh atomically (.off, .obj or .ply by the extension).")
      .def("__repr__",
           [](const Mesh& m) {
             return fmt::format("<reliefseg.Mesh: {} vertices, {} faces>",
                                m.built.mesh.n_vertices(), m.built.mesh.n_faces());
           })
      // Pickled as its two arrays (for Dask and multiprocessing), rebuilt as from_arrays
      // builds: the same vertices and faces in the same order; the reader's report (info()'s
      // repair counts of the original file) is not carried.
      .def(py::pickle(
          [](py::object self) {
            return py::make_tuple(py::array(self.attr("vertices")).attr("copy")(),
                                  py::array(self.attr("faces")).attr("copy")());
          },
          [](const py::tuple& state) {
            if (state.size() != 2) throw InvalidInput("Mesh: a pickled state of two arrays");
            return from_arrays(
                state[0].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(),
                state[1]
                    .cast<py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>>(),
                "refuse");
          }));
  m.def("read_mesh", &read, py::arg("path"), py::arg("non_manifold") = "split",
        py::arg("weld") = false,
        "Reads an OFF, OBJ, PLY or STL file (polygons fan-triangulated, non-manifold parts "
        "split or refused, weld=True merges coincident corners).");
  m.def("synth", &synth, py::arg("name"), py::arg("vertices") = 0, py::arg("seed") = 1,
        py::arg("noise") = 0.02,
        "A synthetic relief scene with its truth, as `reliefseg synth` makes it: a catalogue "
        "name or 'random' (the random family, drawn by seed; it draws its own noise). A "
        "reliefseg.Scene: mesh, labels, boundary, contours, spots, relief_height, "
        "texture_period, mean_edge_length.");
  m.def("score", &score, py::arg("truth"), py::arg("labels"), py::kw_only(),
        py::arg("mesh") = py::none(), py::arg("truth_boundary") = py::none(),
        py::arg("boundary") = py::none(),
        "Per-vertex relief labels against the truth (kappa, iou, accuracy, confusion), and with "
        "mesh, truth_boundary and boundary the boundary distances in mean edge lengths, as "
        "`reliefseg score --json`.");
}

}  // namespace reliefseg::python
