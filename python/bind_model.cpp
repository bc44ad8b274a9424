// The Model class: loading, the compiled model's fields, and the multibody computations
// (multibody/, joint_limits/). The muscle methods are added by bind_muscles.cpp.
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "allmin/joint_limits/joint_limits.hpp"
#include "allmin/model/data.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/dynamics.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "binding.hpp"

namespace py = pybind11;
using allmin::Model;
using namespace allmin::python;

namespace {

// A read-only numpy view of a Model array (the Model is immutable) that keeps the Model alive.
template <auto Member>
py::array model_array(py::object self) {
  const std::vector<double>& v = self_as<ModelHandle>(self, "Model").*Member;
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size())},
              {static_cast<py::ssize_t>(sizeof(double))}, v.data(), self);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

void bind_model_fields(ModelClass& model_class) {
  model_class
      .def_static(
          "load",
          [](std::optional<std::string> path) {
            return std::make_shared<ModelHandle>(
                allmin::load_model(path ? *path : allmin::bundled_model_path()));
          },
          py::arg("path") = py::none(),
          "Load and validate a model file; without a path, the bundled allmin model. Raises "
          "ModelError (with .file, .line, .column, .field) on any problem.")
      .def_readonly("name", &Model::name)
      .def_readonly("source_file", &Model::source_file)
      .def_property_readonly("nbody", &Model::nbody)
      .def_property_readonly("njoint", &Model::njoint)
      .def_property_readonly("ndof", &Model::ndof)
      .def_property_readonly("nmuscle", &Model::nmuscle)
      .def_property_readonly("total_mass", &Model::total_mass, "kg")
      .def_readonly("body_names", &Model::body_names)
      .def_readonly("joint_names", &Model::joint_names)
      .def_readonly("dof_names", &Model::dof_names)
      .def_readonly("muscle_names", &Model::muscle_names)
      .def_readonly("muscle_type", &Model::muscle_type)
      .def_property_readonly("root_body",
                             [](const ModelHandle& s) { return s.body_names[s.root_body]; })
      .def_property_readonly(
          "root_mode", [](const ModelHandle& s) { return std::string(to_string(s.root_mode)); })
      .def_readonly("root_dof_names", &Model::root_dof_names)
      .def_property_readonly(
          "gravity", [](const ModelHandle& s) { return vec3_rows({s.gravity}).reshape({3}); },
          "m/s^2")
      .def_property_readonly("body_mass", &model_array<&Model::body_mass>, "kg, in body order")
      .def_property_readonly(
          "body_parent",
          [](const ModelHandle& s) {
            std::vector<std::optional<std::string>> parents;
            for (int p : s.body_parent)
              parents.push_back(p < 0 ? std::nullopt : std::optional(s.body_names[p]));
            return parents;
          },
          "parent body name of each body (None for the root)")
      .def_property_readonly(
          "body_com", [](const ModelHandle& s) { return vec3_rows(s.body_com); },
          "(nbody, 3) centres of mass in body frames, m")
      .def_property_readonly(
          "body_inertia", [](const ModelHandle& s) { return mat3_stack(s.body_inertia); },
          "(nbody, 3, 3) inertia tensors about the centres of mass, body axes, kg m^2")
      .def_property_readonly("joint_type",
                             [](const ModelHandle& s) {
                               std::vector<std::string> types;
                               for (auto t : s.joint_type) types.emplace_back(to_string(t));
                               return types;
                             })
      .def_property_readonly(
          "dof_range_lower", &model_array<&Model::dof_range_lower>,
          "range of motion of each DoF, lower end, rad (generalized-coordinate order)")
      .def_property_readonly("dof_range_upper", &model_array<&Model::dof_range_upper>,
                             "upper end, rad")
      .def_property_readonly(
          "dof_axis", [](const ModelHandle& s) { return vec3_rows(s.dof_axis); },
          "(ndof, 3) unit axis of each DoF")
      .def_property_readonly(
          "dof_joint",
          [](const ModelHandle& s) {
            std::vector<std::optional<std::string>> joints;
            for (int j : s.dof_joint)
              joints.push_back(j < 0 ? std::nullopt : std::optional(s.joint_names[j]));
            return joints;
          },
          "name of the joint of each DoF, in generalized-coordinate order; None for the six DoFs "
          "of a free root (they belong to no joint)")
      .def_readonly("dof_limit_law", &Model::dof_limit_law, "seed eq. 2 law name of each DoF")
      .def_property_readonly("dof_limit_k", &model_array<&Model::dof_limit_k>,
                             "seed eq. 2 stiffness k, N m/rad")
      .def_property_readonly("dof_limit_d", &model_array<&Model::dof_limit_d>,
                             "seed eq. 2 damping d, N m s/rad")
      .def_property_readonly("dof_limit_lower", &model_array<&Model::dof_limit_lower>,
                             "seed eq. 2 threshold q_l, rad")
      .def_property_readonly("dof_limit_upper", &model_array<&Model::dof_limit_upper>,
                             "seed eq. 2 threshold q_u, rad");
}

// The multibody computations (multibody/, joint_limits/), in the Model's Data.
void bind_multibody(ModelClass& model_class) {
  model_class
      .def_readonly("nq", &Model::nq, "number of position coordinates (20; 27 with a free root)")
      .def_readonly("nv", &Model::nv, "number of velocity coordinates = DoFs")
      .def(
          "neutral_q", [](const ModelHandle& s) { return to_numpy(s.neutral_q()); },
          "q of the neutral posture (all joint angles zero; a free root at its model pose)")
      .def(
          "mass_matrix",
          [](ModelHandle& s, const Array& q) {
            allmin::Data& d = s.data;
            return to_numpy(allmin::mass_matrix(s, d, vector_arg(q, "q", s.nq, "nq")));
          },
          py::arg("q"), "M(q), nv x nv (seed eq. 1)")
      .def(
          "bias_forces",
          [](ModelHandle& s, const Array& q, const Array& qd) {
            allmin::Data& d = s.data;
            return to_numpy(allmin::bias_forces(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                vector_arg(qd, "qd", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"),
          "C(q, qd) of seed eq. 1: gravity, Coriolis and centrifugal generalized forces")
      .def(
          "forward_dynamics",
          [](ModelHandle& s, const Array& q, const Array& qd, const Array& tau) {
            allmin::Data& d = s.data;
            return to_numpy(allmin::forward_dynamics(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                     vector_arg(qd, "qd", s.nv, "nv"),
                                                     vector_arg(tau, "tau", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), "qdd = M^-1 (tau - C)")
      .def(
          "inverse_dynamics",
          [](ModelHandle& s, const Array& q, const Array& qd, const Array& qdd) {
            allmin::Data& d = s.data;
            return to_numpy(allmin::inverse_dynamics(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                     vector_arg(qd, "qd", s.nv, "nv"),
                                                     vector_arg(qdd, "qdd", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), "tau = M qdd + C")
      .def(
          "body_poses",
          [](ModelHandle& s, const Array& q) {
            allmin::Data& d = s.data;
            allmin::kinematics_position(s, d, vector_arg(q, "q", s.nq, "nq"));
            std::vector<allmin::Vec3> positions;
            std::vector<allmin::Mat3> rotations;
            for (const auto& pose : d.body_pose) {
              positions.push_back(pose.p);
              rotations.push_back(pose.R);
            }
            return py::make_tuple(vec3_rows(positions), mat3_stack(rotations));
          },
          py::arg("q"),
          "(positions (nbody, 3), rotations (nbody, 3, 3)) of every body frame in the "
          "world, in body order")
      .def(
          "energy",
          [](ModelHandle& s, const Array& q, const Array& qd) {
            allmin::Data& d = s.data;
            const allmin::Energy e = allmin::energy(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                    vector_arg(qd, "qd", s.nv, "nv"));
            py::dict out;
            out["kinetic"] = e.kinetic;
            out["potential"] = e.potential;
            out["total"] = e.kinetic + e.potential;
            return out;
          },
          py::arg("q"), py::arg("qd"), "kinetic and gravitational potential energy, J")
      .def(
          "center_of_mass",
          [](ModelHandle& s, const Array& q) {
            allmin::Data& d = s.data;
            allmin::kinematics_position(s, d, vector_arg(q, "q", s.nq, "nq"));
            return vec3_rows({allmin::center_of_mass(s, d)}).reshape({3});
          },
          py::arg("q"), "whole-body centre of mass in the world, m")
      .def(
          "joint_limit_forces",
          [](const ModelHandle& s, const Array& q, const Array& qd) {
            Eigen::VectorXd out(s.nv);
            allmin::joint_limit_forces(s, vector_arg(q, "q", s.nq, "nq"),
                                       vector_arg(qd, "qd", s.nv, "nv"), out);
            return to_numpy(out);
          },
          py::arg("q"), py::arg("qd"), "generalized joint-limit forces -f_lmt of seed eq. 2")
      .def("__repr__", [](const ModelHandle& s) {
        return "<allmin.Model '" + s.name + "': " + std::to_string(s.nbody()) + " bodies, " +
               std::to_string(s.njoint()) + " joints, " + std::to_string(s.ndof()) + " DoFs, " +
               std::to_string(s.nmuscle()) + " muscles>";
      });
}

}  // namespace

void bind_model(py::module_& m) {
  ModelClass model_class(m, "Model", "An immutable allmin model loaded from a model file.");
  bind_model_fields(model_class);
  bind_multibody(model_class);
}
