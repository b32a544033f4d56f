// The Python module `reliefseg._reliefseg`: the library's jobs on numpy arrays (docs/python.md).

#include <pybind11/pybind11.h>

#include <memory>

#include "python_support.h"
#include "reliefseg/core/errors.h"

namespace reliefseg::python {

py::object to_python(const nlohmann::json& json) {
  return py::module_::import("json").attr("loads")(json.dump());
}

std::function<void(std::string_view)> progress_from_python(const py::object& callback) {
  if (callback.is_none()) return {};
  // The library copies its options (and so this function) without the GIL: the callable is
  // held through a shared_ptr, whose copies do not touch Python's reference counts.
  const std::shared_ptr<py::object> held(new py::object(callback), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  return [held](std::string_view stage) {
    py::gil_scoped_acquire gil;
    (*held)(std::string(stage));
  };
}

}  // namespace reliefseg::python

PYBIND11_MODULE(_reliefseg, m) {
  namespace py = pybind11;
  using namespace reliefseg;
  m.doc() = "reliefseg: relief segmentation and feature-sensitive part segmentation of meshes";
  // The library's errors keep their message: bad input as ValueError, I/O as OSError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const SolverError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  python::bind_mesh(m);
  python::bind_relief(m);
  python::bind_parts(m);
}
