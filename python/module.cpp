// The Python module allmin._allmin: its exceptions and the bindings of each C++ area, one
// bind_<area> per file (binding.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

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
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const allmin::ModelError& e) {
      py::object error = py::reinterpret_borrow<py::object>(model_error.ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      error.attr("field") = e.field();
      PyErr_SetObject(model_error.ptr(), error.ptr());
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
