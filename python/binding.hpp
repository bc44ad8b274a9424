// Internal header of the Python binding (pybind11), split per C++ area as Pinocchio's
// expose-*.cpp: module.cpp calls one bind_<area>(m) per file. Names mirror the C++ Model and
// the model file: a body, joint, DoF or muscle is called the same everywhere, and lists come in
// model order. The helpers below turn numpy arguments into Eigen vectors (with clear errors)
// and results into numpy arrays (numpy_helpers.cpp).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "allmin/contact/contact.hpp"
#include "allmin/model/data.hpp"
#include "allmin/model/model.hpp"

// One per file; module.cpp calls them in this order (Model first: the others extend it).
void bind_model(pybind11::module_& m);
void bind_data(pybind11::module_& m);
void bind_muscles(pybind11::module_& m);
void bind_simulation(pybind11::module_& m);
void bind_scenario(pybind11::module_& m);
void bind_results(pybind11::module_& m);

namespace allmin::python {

namespace py = pybind11;

// A Model as Python holds it: the immutable model and the one workspace its methods compute in
// (Model.data), reused from call to call instead of a Data sized afresh in each (Pinocchio's
// model/data pair). Each call overwrites it; the methods return copies of their results.
struct ModelHandle : Model {
  explicit ModelHandle(Model model) : Model(std::move(model)), data(*this) {}
  Data data;
};

using ModelClass = py::class_<ModelHandle, std::shared_ptr<ModelHandle>>;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// `self` of a getter that takes the Python object (to own a numpy view) as a T&: a foreign
// object (allmin.Data.qdd.fget(model)) is a TypeError, not a failed cast.
template <class T>
T& self_as(py::handle self, const char* type_name) {
  if (!py::isinstance<T>(self)) {
    throw py::type_error(std::string("expected an allmin.") + type_name + ", got " +
                         py::str(py::type::handle_of(self).attr("__name__")).cast<std::string>());
  }
  return self.cast<T&>();
}

py::array_t<double> vec3_rows(const std::vector<Vec3>& rows);
py::array_t<double> mat3_stack(const std::vector<Mat3>& mats);
py::array_t<double> to_numpy(const Eigen::VectorXd& v);
py::array_t<double> to_numpy(const Eigen::MatrixXd& m);

// The id of the named muscle, or a KeyError.
int muscle_index(const Model& m, const std::string& name);

// A 1-D float array of the given length with finite entries, or a ValueError naming it.
Eigen::VectorXd vector_arg(const Array& a, const char* name, int size, const char* size_name);

// An argument that is a scalar (broadcast) or a 1-D array.
struct Broadcast {
  const char* name;
  const Array& array;
  double operator[](py::ssize_t i) const {
    return array.ndim() == 0 ? array.data()[0] : array.data()[i];
  }
};

// The common length n of arguments that are scalars or 1-D arrays: every 1-D argument must have
// n entries (`required` entries, named `size_name`, if required >= 0; else the same length as the
// other 1-D arguments, 1 if all are scalars). Every entry must be finite. ValueError otherwise.
py::ssize_t broadcast_length(std::initializer_list<Broadcast> args, py::ssize_t required = -1,
                             const char* size_name = nullptr);

// A time (or tolerance) argument that must be finite, and positive if `positive`: ValueError
// naming it otherwise. A NaN time would reach the integrator as a silent no-op or an endless
// loop.
void finite_arg(double value, const char* name, bool positive = false);

// An excitation u must lie in [0, 1], the range of the activation dynamics (Hatze's
// stimulation); it is refused, not clamped, so that a wrong value is seen. ValueError naming it.
void excitation_arg(double u, const std::string& name);

// Activities must lie in [0, 1] (the range of eq. 4).
void check_activity(const Broadcast& a, py::ssize_t n);

// Contacts from a Python dict (bind_scenario.cpp), for Simulation(contacts=...).
ContactModel contacts_arg(const Model& model, const py::dict& spec);

}  // namespace allmin::python
