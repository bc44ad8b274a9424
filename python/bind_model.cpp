// The Model class: loading, the compiled model's fields, and the multibody computations
// (multibody/, joint_limits/). The muscle methods are added by bind_muscles.cpp.
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "binding.hpp"
#include "joint_limits/joint_limits.hpp"
#include "model/data.hpp"
#include "model/load_model.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematics.hpp"

namespace py = pybind11;
using allmin::Model;
using namespace allmin::python;

void bind_model(py::module_& m) {
  ModelClass model_class(m, "Model", "An immutable allmin model loaded from a model file.");
  model_class
      .def_static(
          "load",
          [](std::optional<std::string> path) {
            return std::make_shared<Model>(
                allmin::load_model(path ? *path : allmin::bundled_model_path()));
          },
          py::arg("path") = py::none(),
          "Load and validate a model file; without a path, the bundled allmin model. Raises "
          "ModelError (with .file, .line, .column, .field) on any problem.")
      .def_readonly("name", &Model::name)
      .def_readonly("source_file", &Model::source_file)
      .def_property_readonly("n_bodies", &Model::nbody)
      .def_property_readonly("n_joints", &Model::njoint)
      .def_property_readonly("n_dofs", &Model::ndof)
      .def_property_readonly("n_muscles", &Model::nmuscle)
      .def_property_readonly("total_mass", &Model::total_mass, "kg")
      .def_readonly("body_names", &Model::body_names)
      .def_readonly("joint_names", &Model::joint_names)
      .def_readonly("dof_names", &Model::dof_names)
      .def_readonly("muscle_names", &Model::muscle_names)
      .def_readonly("muscle_types", &Model::muscle_type)
      .def_property_readonly("root_body", [](const Model& s) { return s.body_names[s.root_body]; })
      .def_property_readonly("root_mode",
                             [](const Model& s) { return std::string(to_string(s.root_mode)); })
      .def_readonly("root_dof_names", &Model::root_dof_names)
      .def_property_readonly(
          "gravity", [](const Model& s) { return vec3_rows({s.gravity}).reshape({3}); }, "m/s^2")
      .def_readonly("body_masses", &Model::body_mass, "kg, in body order")
      .def_property_readonly(
          "body_parents",
          [](const Model& s) {
            std::vector<std::optional<std::string>> parents;
            for (int p : s.body_parent)
              parents.push_back(p < 0 ? std::nullopt : std::optional(s.body_names[p]));
            return parents;
          },
          "parent body name of each body (None for the root)")
      .def_property_readonly(
          "body_coms", [](const Model& s) { return vec3_rows(s.body_com); },
          "(n_bodies, 3) centres of mass in body frames, m")
      .def_property_readonly(
          "body_inertias", [](const Model& s) { return mat3_stack(s.body_inertia); },
          "(n_bodies, 3, 3) inertia tensors about the centres of mass, body axes, kg m^2")
      .def_property_readonly("joint_types",
                             [](const Model& s) {
                               std::vector<std::string> types;
                               for (auto t : s.joint_type) types.emplace_back(to_string(t));
                               return types;
                             })
      .def_property_readonly(
          "dof_ranges",
          [](const Model& s) {
            py::array_t<double> out({static_cast<py::ssize_t>(s.ndof()), py::ssize_t{2}});
            auto v = out.mutable_unchecked<2>();
            for (int d = 0; d < s.ndof(); ++d) {
              v(d, 0) = s.dof_range_lower[d];
              v(d, 1) = s.dof_range_upper[d];
            }
            return out;
          },
          "(n_dofs, 2) range of motion [lower, upper] in rad, in generalized-coordinate order")
      .def_property_readonly(
          "dof_axes", [](const Model& s) { return vec3_rows(s.dof_axis); }, "(n_dofs, 3)")
      .def_property_readonly(
          "dof_joints",
          [](const Model& s) {
            std::vector<std::optional<std::string>> joints;
            for (int j : s.dof_joint)
              joints.push_back(j < 0 ? std::nullopt : std::optional(s.joint_names[j]));
            return joints;
          },
          "name of the joint of each DoF, in generalized-coordinate order; None for the six DoFs "
          "of a free root (they belong to no joint)")
      .def_property_readonly(
          "dof_limit_laws",
          [](const Model& s) {
            py::list laws;
            for (int d = 0; d < s.ndof(); ++d) {
              py::dict law;
              law["name"] = s.dof_limit_law[d];
              law["k"] = s.dof_limit_k[d];
              law["d"] = s.dof_limit_d[d];
              law["lower"] = s.dof_limit_lower[d];
              law["upper"] = s.dof_limit_upper[d];
              laws.append(law);
            }
            return laws;
          },
          "seed eq. 2 parameters per DoF (k N m/rad, d N m s/rad, thresholds rad)");
  model_class
      .def_readonly("nq", &Model::nq, "number of position coordinates (20; 27 with a free root)")
      .def_readonly("nv", &Model::nv, "number of velocity coordinates = DoFs")
      .def(
          "neutral_q", [](const Model& s) { return to_numpy(s.neutral_q()); },
          "q of the neutral posture (all joint angles zero; a free root at its model pose)")
      .def(
          "mass_matrix",
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
            return to_numpy(allmin::mass_matrix(s, d, vector_arg(q, "q", s.nq, "nq")));
          },
          py::arg("q"), "M(q), nv x nv (seed eq. 1)")
      .def(
          "bias_forces",
          [](const Model& s, const Array& q, const Array& qd) {
            allmin::Data d(s);
            return to_numpy(allmin::bias_forces(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                vector_arg(qd, "qd", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"),
          "C(q, qd) of seed eq. 1: gravity, Coriolis and centrifugal generalized forces")
      .def(
          "forward_dynamics",
          [](const Model& s, const Array& q, const Array& qd, const Array& tau) {
            allmin::Data d(s);
            return to_numpy(allmin::forward_dynamics(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                     vector_arg(qd, "qd", s.nv, "nv"),
                                                     vector_arg(tau, "tau", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), "qdd = M^-1 (tau - C)")
      .def(
          "inverse_dynamics",
          [](const Model& s, const Array& q, const Array& qd, const Array& qdd) {
            allmin::Data d(s);
            return to_numpy(allmin::inverse_dynamics(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                     vector_arg(qd, "qd", s.nv, "nv"),
                                                     vector_arg(qdd, "qdd", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), "tau = M qdd + C")
      .def(
          "body_poses",
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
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
          "(positions (n_bodies, 3), rotations (n_bodies, 3, 3)) of every body frame in the "
          "world, in body order")
      .def(
          "energy",
          [](const Model& s, const Array& q, const Array& qd) {
            allmin::Data d(s);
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
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
            allmin::kinematics_position(s, d, vector_arg(q, "q", s.nq, "nq"));
            return vec3_rows({allmin::center_of_mass(s, d)}).reshape({3});
          },
          py::arg("q"), "whole-body centre of mass in the world, m")
      .def(
          "joint_limit_forces",
          [](const Model& s, const Array& q, const Array& qd) {
            Eigen::VectorXd out(s.nv);
            allmin::joint_limit_forces(s, vector_arg(q, "q", s.nq, "nq"),
                                       vector_arg(qd, "qd", s.nv, "nv"), out);
            return to_numpy(out);
          },
          py::arg("q"), py::arg("qd"), "generalized joint-limit forces -f_lmt of seed eq. 2")
      .def("__repr__", [](const Model& s) {
        return "<allmin.Model '" + s.name + "': " + std::to_string(s.nbody()) + " bodies, " +
               std::to_string(s.njoint()) + " joints, " + std::to_string(s.ndof()) + " DoFs, " +
               std::to_string(s.nmuscle()) + " muscles>";
      });
}
