// The Python module allmin._allmin: its exceptions and the bindings of each C++ area, one
// bind_<area> per file (binding.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cerrno>

#include "allmin/model_file/load_model.hpp"
#include "allmin/simulation/integrator.hpp"
#include "allmin/validation/report_json.hpp"
#include "binding.hpp"

namespace py = pybind11;
using allmin::Model;

PYBIND11_MODULE(_allmin, m) {
  m.doc() = "allmin: the allmin musculoskeletal model (C++ core)";
  m.attr("__version__") = "0.1.0";

  // ModelError carries the file, line, column and field of the problem as attributes.
  static py::exception<allmin::ModelError> model_error(m, "ModelError", PyExc_ValueError);
  // A missing model, scenario or stimulation file: both a ModelError (with its attributes) and
  // a FileNotFoundError (errno ENOENT, filename: the missing path), so that either `except`
  // catches it. A handle kept for the interpreter's life, as pybind11 keeps model_error.
  static py::handle missing_file = [&m] {
    const py::tuple bases = py::make_tuple(model_error, py::handle(PyExc_FileNotFoundError));
    PyObject* type = PyErr_NewExceptionWithDoc(
        "allmin._allmin.MissingFileError",
        "A file that does not exist: a ModelError and a FileNotFoundError.", bases.ptr(), nullptr);
    if (type == nullptr) throw py::error_already_set();
    // The ModelError line as its text (OSError's would be "[Errno 2] ...: 'filename'").
    py::setattr(type, "__str__",
                py::module_::import("builtins").attr("BaseException").attr("__str__"));
    m.attr("MissingFileError") = py::handle(type);
    return py::handle(type);
  }();
  py::register_exception_translator([](std::exception_ptr p) {
    const auto error_of = [](py::handle type, const allmin::ModelError& e) {
      py::object error = type(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      error.attr("field") = e.field();
      return error;
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const allmin::MissingFileError& e) {
      py::object error = error_of(missing_file, e);
      error.attr("errno") = ENOENT;
      error.attr("strerror") = "No such file or directory";
      error.attr("filename") = e.path();
      PyErr_SetObject(missing_file.ptr(), error.ptr());
    } catch (const allmin::ModelError& e) {
      PyErr_SetObject(model_error.ptr(), error_of(model_error, e).ptr());
    }
  });

  m.def("bundled_model_path", &allmin::bundled_model_path,
        "Path of the bundled allmin model file (models/allmin.yaml).");

  m.def(
      "validate",
      [](const allmin::python::ModelHandle& model, bool curves) {
        const allmin::validation::Report report = allmin::validation::validate(model, curves);
        return py::module_::import("json").attr("loads")(
            allmin::validation::report_json(report, model.source_file, curves).dump());
      },
      py::arg("model"), py::arg("curves") = false,
      "The model against published human data, as `allmin validate --json` reports it: a dict "
      "with 'passed' and 'checks' (each with name, value, unit, reference, band, source, pass, "
      "detail, ...), and 'curves' (the figures' data) when curves=True (docs/validation.md).");

  // A failed integration (non-finite state, solver error); its message names time and state.
  static py::exception<allmin::IntegrationError> integration_error(m, "IntegrationError",
                                                                   PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const allmin::IntegrationError& e) {
      integration_error(e.what());  // the message names the time and the state
    }
  });

  bind_model(m);
  bind_data(m);
  bind_muscles(m);
  bind_simulation(m);
  bind_scenario(m);
  bind_results(m);
}
