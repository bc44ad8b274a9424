// Python bindings (pybind11). Names mirror the C++ Model and the model file: a body, joint, DoF
// or muscle is called the same everywhere, and lists come in model order.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "joint_limits/joint_limits.hpp"
#include "model/load_model.hpp"
#include "multibody/dynamics.hpp"

namespace py = pybind11;
using allmin::Model;

namespace {

py::array_t<double> vec3_rows(const std::vector<allmin::Vec3>& rows) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < 3; ++k) view(i, k) = rows[i][k];
  return out;
}

py::array_t<double> mat3_stack(const std::vector<allmin::Mat3>& mats) {
  py::array_t<double> out({static_cast<py::ssize_t>(mats.size()), py::ssize_t{3}, py::ssize_t{3}});
  auto view = out.mutable_unchecked<3>();
  for (size_t i = 0; i < mats.size(); ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) view(i, r, c) = mats[i](r, c);
  return out;
}

int muscle_index(const Model& m, const std::string& name) {
  const int id = m.muscle_id(name);
  if (id < 0) throw py::key_error("no muscle named '" + name + "'");
  return id;
}

py::dict muscle_parameters(const Model& m, const std::string& name) {
  const allmin::MuscleParameters& p = m.muscle_params[muscle_index(m, name)];
  py::dict d;
  d["F_max"] = p.F_max;
  d["l_CEopt"] = p.l_CEopt;
  d["dW_asc"] = p.dW_asc;
  d["l_SEE0"] = p.l_SEE0;
  d["dW_des"] = p.dW_des;
  d["nu_des"] = p.nu_des;
  d["nu_asc"] = p.nu_asc;
  d["A_rel0"] = p.A_rel0;
  d["B_rel0"] = p.B_rel0;
  d["S_e"] = p.S_e;
  d["F_e"] = p.F_e;
  d["L_PEE0"] = p.L_PEE0;
  d["nu_PEE"] = p.nu_PEE;
  d["F_PEE"] = p.F_PEE;
  d["dU_SEEnll"] = p.dU_SEEnll;
  d["dU_SEEl"] = p.dU_SEEl;
  d["dF_SEE0"] = p.dF_SEE0;
  d["D_SE"] = p.D_SE;
  d["R_SE"] = p.R_SE;
  return d;
}

// A 1-D float array of the given length with finite entries, or a ValueError naming it.
Eigen::VectorXd vector_arg(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                           const char* name, int size, const char* size_name) {
  if (a.ndim() != 1 || a.shape(0) != size) {
    throw py::value_error(std::string(name) + " must be a 1-D array of " + std::to_string(size) +
                          " entries (" + size_name + "), got shape (" +
                          (a.ndim() == 0 ? std::string() : std::to_string(a.shape(0))) +
                          (a.ndim() > 1 ? ", ...)" : ")"));
  }
  Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(a.data(), size);
  for (int i = 0; i < size; ++i) {
    if (!std::isfinite(v[i])) {
      throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] is not finite");
    }
  }
  return v;
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
  return out;
}

}  // namespace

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

  py::class_<Model, std::shared_ptr<Model>>(m, "Model",
                                            "An immutable allmin model loaded from a model file.")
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
      .def_property_readonly("dof_joints",
                             [](const Model& s) {
                               std::vector<std::string> joints;
                               for (int j : s.dof_joint) joints.push_back(s.joint_names[j]);
                               return joints;
                             })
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
          "seed eq. 2 parameters per DoF (k N m/rad, d N m s/rad, thresholds rad)")
      .def("muscle_parameters", &muscle_parameters, py::arg("name"),
           "All Haeufle 2014 parameters of the named muscle (after overrides)")
      .def(
          "muscle_spans",
          [](const Model& s, const std::string& name) {
            const int i = muscle_index(s, name);
            std::vector<std::string> dofs;
            for (int k = 0; k < s.muscle_spannum[i]; ++k)
              dofs.push_back(s.dof_names[s.span_dof[s.muscle_spanadr[i] + k]]);
            return dofs;
          },
          py::arg("name"), "Names of the DoFs the muscle spans")
      .def_property_readonly("activation_parameters",
                             [](const Model& s) {
                               py::dict d;
                               d["rho_model"] = std::string(to_string(s.activation.rho_model));
                               d["M_H"] = s.activation.M_H;
                               d["a0"] = s.activation.a0;
                               d["nu"] = s.activation.nu;
                               d["gamma_c"] = s.activation.gamma_c;
                               d["rho0"] = s.activation.rho0;
                               d["k"] = s.activation.k;
                               return d;
                             })
      .def_readonly("nq", &Model::nq, "number of position coordinates (20; 27 with a free root)")
      .def_readonly("nv", &Model::nv, "number of velocity coordinates = DoFs")
      .def(
          "neutral_q",
          [](const Model& s) {
            Eigen::VectorXd q = Eigen::VectorXd::Zero(s.nq);
            if (s.root_mode == allmin::RootMode::free) {
              q.head<3>() = s.root_position;
              const Eigen::Quaterniond r(s.root_rotation);
              q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
            }
            return to_numpy(q);
          },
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
