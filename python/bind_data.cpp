// The workspace Data (model/data.hpp) as zero-copy numpy views: every array of a Data is a
// numpy array over the Data's own memory, whose base is the Python Data object, so that a view
// keeps its Data (and the Model or Simulation that owns it) alive. Data is sized once and never
// reallocated, so the views stay valid. Writing to a view writes the Data (the inputs:
// muscle_lce, body_applied_wrench, ...). Model.data is the workspace the Model's methods
// compute in; Simulation.data the simulation's, at its current state.
#include <pybind11/stl.h>

#include <type_traits>
#include <vector>

#include "allmin/model/data.hpp"
#include "binding.hpp"

namespace py = pybind11;
using allmin::Data;
using namespace allmin::python;

namespace {

constexpr py::ssize_t kDouble = sizeof(double);

py::array view(py::handle owner, double* first, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  return py::array(py::dtype::of<double>(), std::move(shape), std::move(strides), first, owner);
}

py::array view(py::handle owner, Eigen::VectorXd& v) {
  return view(owner, v.data(), {v.size()}, {kDouble});
}

py::array view(py::handle owner, std::vector<double>& v) {
  return view(owner, v.data(), {static_cast<py::ssize_t>(v.size())}, {kDouble});
}

py::array view(py::handle owner, Eigen::MatrixXd& m) {  // column-major
  return view(owner, m.data(), {m.rows(), m.cols()}, {kDouble, kDouble * m.rows()});
}

py::array view(py::handle owner, allmin::MatXRowMajor& m) {
  return view(owner, m.data(), {m.rows(), m.cols()}, {kDouble * m.cols(), kDouble});
}

template <int N>
py::array view(py::handle owner, Eigen::Matrix<double, N, 1>& v) {
  return view(owner, v.data(), {N}, {kDouble});
}

// (n, N) rows of fixed-size vectors (Vec3, Vec6), one record of sizeof(T) bytes each.
template <int N>
py::array view(py::handle owner, std::vector<Eigen::Matrix<double, N, 1>>& rows) {
  using T = Eigen::Matrix<double, N, 1>;
  static_assert(sizeof(T) >= N * sizeof(double));
  return view(owner, rows.empty() ? nullptr : rows[0].data(),
              {static_cast<py::ssize_t>(rows.size()), N},
              {static_cast<py::ssize_t>(sizeof(T)), kDouble});
}

// 0/1 flags (std::vector<char>) as a numpy bool array.
py::array view(py::handle owner, std::vector<char>& flags) {
  static_assert(sizeof(char) == sizeof(bool));
  return py::array(py::dtype::of<bool>(), {static_cast<py::ssize_t>(flags.size())},
                   {py::ssize_t{1}}, flags.data(), owner);
}

// Rotations R (n, 3, 3) or positions p (n, 3) of a list of Transforms (or one).
py::array rotations(py::handle owner, std::vector<allmin::Transform>& poses) {
  return view(owner, poses.empty() ? nullptr : poses[0].R.data(),
              {static_cast<py::ssize_t>(poses.size()), 3, 3},
              {static_cast<py::ssize_t>(sizeof(allmin::Transform)), kDouble, 3 * kDouble});
}

py::array positions(py::handle owner, std::vector<allmin::Transform>& poses) {
  return view(owner, poses.empty() ? nullptr : poses[0].p.data(),
              {static_cast<py::ssize_t>(poses.size()), 3},
              {static_cast<py::ssize_t>(sizeof(allmin::Transform)), kDouble});
}

// The getter of a view of Data::*Member.
template <auto Member>
py::array member(py::object self) {
  return view(self, self_as<Data>(self, "Data").*Member);
}

}  // namespace

void bind_data(py::module_& m) {
  py::class_<Data> data(
      m, "Data",
      "The workspace of a Model (MuJoCo's mjData, Pinocchio's Data): inputs and what each "
      "computation stage derives from them, as numpy views of its memory (no copies; a view "
      "keeps the Data alive). Model.data is the one the Model's methods compute in (each call "
      "overwrites it), Simulation.data the simulation's at its current state. Names and "
      "shapes as in model/data.hpp; poses as body_pose_R (n, 3, 3) and body_pose_p (n, 3).");
  // Inputs.
  data.def_property_readonly("root_pose_R",
                             [](py::object self) {
                               return view(self, self_as<Data>(self, "Data").root_pose.R.data(),
                                           {3, 3}, {kDouble, 3 * kDouble});
                             })
      .def_property_readonly("root_pose_p",
                             [](py::object self) {
                               return view(self, self_as<Data>(self, "Data").root_pose.p.data(),
                                           {3}, {kDouble});
                             })
      .def_property_readonly("root_velocity", &member<&Data::root_velocity>)
      .def_property_readonly("root_acceleration", &member<&Data::root_acceleration>)
      .def_property_readonly("body_applied_wrench", &member<&Data::body_applied_wrench>)
      .def_property_readonly("body_external_wrench", &member<&Data::body_external_wrench>)
      .def_property_readonly("muscle_lce", &member<&Data::muscle_lce>)
      .def_property_readonly("muscle_gamma", &member<&Data::muscle_gamma>)
      .def_property_readonly("muscle_excitation", &member<&Data::muscle_excitation>);
  // Position and velocity stages.
  data.def_property_readonly(
          "body_pose_R",
          [](py::object self) { return rotations(self, self_as<Data>(self, "Data").body_pose); })
      .def_property_readonly(
          "body_pose_p",
          [](py::object self) { return positions(self, self_as<Data>(self, "Data").body_pose); })
      .def_property_readonly("joint_sin", &member<&Data::joint_sin>)
      .def_property_readonly("joint_cos", &member<&Data::joint_cos>)
      .def_property_readonly("dof_motion", &member<&Data::dof_motion>)
      .def_property_readonly("body_velocity", &member<&Data::body_velocity>)
      .def_property_readonly("body_bias_acc", &member<&Data::body_bias_acc>);
  // Dynamics.
  data.def_property_readonly("body_acceleration", &member<&Data::body_acceleration>)
      .def_property_readonly("body_force", &member<&Data::body_force>)
      .def_property_readonly("mass_matrix", &member<&Data::mass_matrix>)
      .def_property_readonly("mass_factor", &member<&Data::mass_factor>)
      .def_property_readonly("bias", &member<&Data::bias>)
      .def_property_readonly("tau", &member<&Data::tau>)
      .def_property_readonly("joint_limit_force", &member<&Data::joint_limit_force>)
      .def_property_readonly("generalized_force", &member<&Data::generalized_force>)
      .def_property_readonly("qdd", &member<&Data::qdd>);
  // Muscle paths and muscles.
  data.def_property_readonly("path_point_world", &member<&Data::path_point_world>)
      .def_property_readonly("path_point_active", &member<&Data::path_point_active>)
      .def_property_readonly("muscle_length", &member<&Data::muscle_length>)
      .def_property_readonly("muscle_moment_arm", &member<&Data::muscle_moment_arm>)
      .def_property_readonly("muscle_velocity", &member<&Data::muscle_velocity>)
      .def_property_readonly("muscle_isometric", &member<&Data::muscle_isometric>)
      .def_property_readonly("muscle_activity", &member<&Data::muscle_activity>)
      .def_property_readonly("muscle_force", &member<&Data::muscle_force>)
      .def_property_readonly("muscle_dlce", &member<&Data::muscle_dlce>)
      .def_property_readonly("muscle_dgamma", &member<&Data::muscle_dgamma>)
      .def_property_readonly("muscle_generalized_force", &member<&Data::muscle_generalized_force>);

  ModelClass model_class = m.attr("Model");
  model_class.def_property_readonly(
      "data", [](ModelHandle& model) -> Data& { return model.data; },
      py::return_value_policy::reference_internal,
      "the workspace the Model's methods compute in (one per Model, reused; each call "
      "overwrites it), as numpy views");
}
