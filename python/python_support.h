#pragma once

// What the module's bindings share: the Mesh object Python holds, numpy arrays that own the
// library's vectors (moved, not copied), and the user's spots and contours as Python values.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>

#include <fmt/format.h>
#include <array>
#include <cctype>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "enum_names.h"
#include "reliefseg/core/annotations.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/mesh_builder.h"

namespace reliefseg::python {

namespace py = pybind11;

/// A mesh as Python holds it: the built mesh and its faces as corner triples, so that both
/// `vertices` and `faces` are numpy views of memory the object owns.
struct Mesh {
  explicit Mesh(BuiltMesh built);
  BuiltMesh built;
  std::vector<std::array<std::int32_t, 3>> faces;
};

/// A mesh the library made (a scene, a cut, a remeshing level) as a Python Mesh, moved in.
py::object as_mesh(SurfaceMesh&& mesh);

/// A numpy array that takes over `values` (no copy), in C order with `shape` (default: one
/// dimension of values.size()).
template <class Container>
py::array to_numpy(Container&& values, std::vector<py::ssize_t> shape = {}) {
  using T = std::remove_cvref_t<decltype(*values.data())>;
  auto* owned = new std::remove_cvref_t<Container>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::remove_cvref_t<Container>*>(p); });
  if (shape.empty()) shape = {py::ssize_t(owned->size())};
  return py::array_t<T>(shape, owned->data(), owner);
}

/// A numpy array that takes over an Eigen matrix (no copy): Fortran order, as Eigen stores it.
inline py::array to_numpy(Eigen::MatrixXd&& values) {
  auto* owned = new Eigen::MatrixXd(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<Eigen::MatrixXd*>(p); });
  const auto item = py::ssize_t(sizeof(double));
  return py::array_t<double>({py::ssize_t(owned->rows()), py::ssize_t(owned->cols())},
                             {item, item * py::ssize_t(owned->rows())}, owned->data(), owner);
}

/// A library JSON value as the Python value json.loads gives.
py::object to_python(const nlohmann::json& json);

/// Curves as Python: a list of dicts {"closed": bool, "points": (n, 3) float64 array}.
py::list curves_to_python(const std::vector<Curve>& curves);

/// Training spots from a path to a spots.json, or from a dict in its layout
/// (docs/formats.md); read and checked by the library's own reader.
TrainingSpots spots_from_python(const py::object& spots);

/// Contours from a path to a contour.json, a dict in its layout, or a list whose items are
/// dicts {"closed", "points"} or (n, 3) arrays (closed curves).
std::vector<Curve> curves_from_python(const py::object& curves);

/// A progress callback for the library that calls a Python callable (or nothing for None)
/// with the stage's name, holding the GIL only for the call.
std::function<void(std::string_view)> progress_from_python(const py::object& callback);

/// The value of an enum option named as the CLI names it (apps/reliefseg/enum_names.h), in any
/// case. \throw InvalidInput naming the option and the choices.
template <class Enum>
Enum enum_from(const std::string& name, std::string_view option) {
  if (const std::optional<Enum> value = cli::from_name<Enum>(name)) return *value;
  throw InvalidInput(
      fmt::format("{} '{}' is not one of {}", option, name, cli::names_joined<Enum>(", ")));
}

/// Runs `work` with the GIL released.
template <class F>
auto without_gil(F&& work) {
  py::gil_scoped_release release;
  return work();
}

void bind_mesh(py::module_& m);
void bind_relief(py::module_& m);
void bind_parts(py::module_& m);

}  // namespace reliefseg::python
