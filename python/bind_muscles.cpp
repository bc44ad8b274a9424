// Model's muscle methods (paths, moment arms, equilibria, activation) and the MTU functions
// mtu_eval and mtu_equilibrium (muscles/).
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "allmin/model/data.hpp"
#include "allmin/model/muscle_parameters.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/activation.hpp"
#include "allmin/muscles/equilibrium.hpp"
#include "allmin/muscles/mtu.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "binding.hpp"

namespace py = pybind11;
using allmin::Model;
using namespace allmin::python;

namespace {

// One muscle's parameters, keyed and ordered as the model file's list (the X-macro).
py::dict muscle_parameters(const ModelHandle& m, const std::string& name) {
  const int muscle = muscle_index(m, name);
  py::dict d;
  for (const allmin::MuscleParameterInfo& info : allmin::kMuscleParameters)
    d[py::str(std::string(info.name))] = (m.muscle_params.*info.array)[muscle];
  return d;
}

std::string_view to_string(allmin::MtuBranch branch) {
  switch (branch) {
    case allmin::MtuBranch::concentric:
      return "concentric";
    case allmin::MtuBranch::eccentric:
      return "eccentric";
    case allmin::MtuBranch::no_real_root:
      return "no_real_root";
  }
  return "?";
}

// Haeufle et al. 2014 MTU of the named muscle, elementwise over broadcast arguments.
py::dict mtu_eval(const ModelHandle& s, const std::string& name, const Array& l_ce,
                  const Array& l_mtu, const Array& dl_mtu, const Array& a) {
  const allmin::MtuConstants& c = s.muscle_constants[muscle_index(s, name)];
  const Broadcast b_lce{"l_ce", l_ce}, b_lmtu{"l_mtu", l_mtu}, b_dlmtu{"dl_mtu", dl_mtu},
      b_a{"a", a};
  const py::ssize_t n = broadcast_length({b_lce, b_lmtu, b_dlmtu, b_a});
  check_activity(b_a, n);
  py::array_t<double> F_MTU(n), dl_CE(n), F_SEE(n), F_PEE(n), F_isom(n), F_CE(n), F_SDE(n);
  double *o_MTU = F_MTU.mutable_data(), *o_dlCE = dl_CE.mutable_data(),
         *o_SEE = F_SEE.mutable_data(), *o_PEE = F_PEE.mutable_data(),
         *o_isom = F_isom.mutable_data(), *o_CE = F_CE.mutable_data(),
         *o_SDE = F_SDE.mutable_data();
  std::vector<std::string> branch;
  branch.reserve(static_cast<size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    const allmin::MtuForces f = allmin::evaluate_mtu(c, b_lce[i], b_lmtu[i], b_dlmtu[i], b_a[i]);
    o_MTU[i] = f.F_MTU;
    o_dlCE[i] = f.dl_CE;
    o_SEE[i] = f.F_SEE;
    o_PEE[i] = f.F_PEE;
    o_isom[i] = f.F_isom;
    o_CE[i] = f.F_CE;
    o_SDE[i] = f.F_SDE;
    branch.emplace_back(to_string(f.branch));
  }
  py::dict d;
  d["F_MTU"] = F_MTU;
  d["dl_CE"] = dl_CE;
  d["F_SEE"] = F_SEE;
  d["F_PEE"] = F_PEE;
  d["F_isom"] = F_isom;
  d["F_CE"] = F_CE;
  d["F_SDE"] = F_SDE;
  d["branch"] = branch;
  return d;
}

// Kinematics and the path stage at posture q: world path points, L and dL/dq in d.
void compute_paths(const ModelHandle& s, allmin::Data& d, const Array& q) {
  allmin::kinematics_position(s, d, vector_arg(q, "q", s.nq, "nq"));
  allmin::muscle_paths(s, d);
}

// Paths: lengths, moment arms, velocities, path points, generalized forces (muscles/muscle_path).
void bind_muscle_paths(ModelClass& model_class) {
  model_class
      .def("muscle_parameters", &muscle_parameters, py::arg("name"),
           "All Haeufle 2014 parameters of the named muscle (after overrides)")
      .def(
          "muscle_spans",
          [](const ModelHandle& s, const std::string& name) {
            const int i = muscle_index(s, name);
            std::vector<std::string> dofs;
            for (int k = 0; k < s.muscle_spannum[i]; ++k)
              dofs.push_back(s.dof_names[s.span_dof[s.muscle_spanadr[i] + k]]);
            return dofs;
          },
          py::arg("name"), "Names of the DoFs the muscle spans")
      .def_property_readonly(
          "muscle_dof",
          [](const ModelHandle& s) {
            std::vector<std::vector<std::string>> dofs(s.nmuscle());
            for (int i = 0; i < s.nmuscle(); ++i)
              for (int k = 0; k < s.muscle_dofnum[i]; ++k)
                dofs[i].push_back(s.dof_names[s.muscle_dof[s.muscle_dofadr[i] + k]]);
            return dofs;
          },
          "per muscle, the names of every DoF of the joints its path crosses (ascending DoF "
          "order): the only DoFs its length can depend on. A superset of muscle_spans (a "
          "universal joint's other axis).")
      .def_property_readonly(
          "muscle_rest_lengths",
          [](const ModelHandle& s) {
            py::array_t<double> out(s.nmuscle());
            for (int i = 0; i < s.nmuscle(); ++i)
              out.mutable_data()[i] = s.muscle_params.l_CEopt[i] + s.muscle_params.l_SEE0[i];
            return out;
          },
          "(nmuscle,) l_CEopt + l_SEE0 of each muscle, m")
      .def(
          "muscle_lengths",
          [](ModelHandle& s, const Array& q) {
            allmin::Data& d = s.data;
            compute_paths(s, d, q);
            return to_numpy(d.muscle_length);
          },
          py::arg("q"), "(nmuscle,) MTU lengths L at posture q, m")
      .def(
          "moment_arms",
          [](ModelHandle& s, const Array& q) {
            allmin::Data& d = s.data;
            compute_paths(s, d, q);
            return to_numpy(Eigen::MatrixXd(d.muscle_moment_arm));
          },
          py::arg("q"),
          "(nmuscle, nv) dL/dq at posture q, m/rad (analytic). dL/dq > 0: the muscle lengthens "
          "as q grows, so its tension F drives q negative (generalized force -dL/dq F).")
      .def(
          "muscle_velocities",
          [](ModelHandle& s, const Array& q, const Array& qd) {
            allmin::Data& d = s.data;
            compute_paths(s, d, q);
            allmin::muscle_velocities(s, d, vector_arg(qd, "qd", s.nv, "nv"));
            return to_numpy(d.muscle_velocity);
          },
          py::arg("q"), py::arg("qd"), "(nmuscle,) MTU velocities dL/dt = (dL/dq) qd, m/s")
      .def(
          "path_points",
          [](ModelHandle& s, const Array& q) {
            allmin::Data& d = s.data;
            compute_paths(s, d, q);
            allmin::muscle_path_points(s, d);
            py::list out;
            for (int i = 0; i < s.nmuscle(); ++i) {
              std::vector<allmin::Vec3> points;
              for (int k = s.muscle_pathadr[i]; k < s.muscle_pathadr[i] + s.muscle_pathnum[i]; ++k)
                if (d.path_point_active[k]) points.push_back(d.path_point_world[k]);
              out.append(vec3_rows(points));
            }
            return out;
          },
          py::arg("q"),
          "per muscle, a (k, 3) array of the world positions of the points on its path at "
          "posture q, origin to insertion (fixed points, and the rim points of the deflection "
          "ellipses that deflect the path), m")
      .def(
          "muscle_generalized_forces",
          [](ModelHandle& s, const Array& q, const Array& f_mtu) {
            allmin::Data& d = s.data;
            compute_paths(s, d, q);
            d.muscle_force = vector_arg(f_mtu, "f_mtu", s.nmuscle(), "nmuscle");
            allmin::muscle_generalized_forces(s, d);
            return to_numpy(d.muscle_generalized_force);
          },
          py::arg("q"), py::arg("f_mtu"),
          "(nv,) generalized muscle forces -(dL/dq)^T F_MTU at posture q for MTU forces f_mtu "
          "(nmuscle,) in N");
}

// Equilibria and activation (muscles/equilibrium, muscles/activation).
void bind_muscle_dynamics(ModelClass& model_class) {
  model_class
      .def(
          "equilibrium_lce",
          [](ModelHandle& s, const Array& q, const Array& a, bool return_status) -> py::object {
            allmin::Data& d = s.data;
            compute_paths(s, d, q);
            const Broadcast b_a{"a", a};
            broadcast_length({b_a}, s.nmuscle(), "nmuscle");
            check_activity(b_a, s.nmuscle());
            py::array_t<double> l_ce(s.nmuscle());
            std::vector<std::string> status;
            for (int i = 0; i < s.nmuscle(); ++i) {
              const allmin::Equilibrium e =
                  allmin::equilibrium_lce(s.muscle_constants[i], d.muscle_length[i], b_a[i]);
              l_ce.mutable_data()[i] = e.l_CE;
              status.emplace_back(allmin::to_string(e.status));
            }
            if (return_status) return py::make_tuple(l_ce, status);
            return l_ce;
          },
          py::arg("q"), py::arg("a"), py::arg("return_status") = false,
          "(nmuscle,) CE lengths in static equilibrium (dl_MTU = dl_CE = 0: F_CE + F_PEE = "
          "F_SEE) at the MTU lengths of posture q, for activity a (scalar or (nmuscle,), in "
          "[0, 1]), m. With return_status=True, (l_ce, statuses) with each status 'ok', "
          "'tendon_slack' or 'no_equilibrium' (then l_ce is the shortest CE length searched).")
      .def(
          "activation_rhs",
          [](const ModelHandle& s, const Array& u, const Array& gamma) {
            const Broadcast b_u{"u", u}, b_gamma{"gamma", gamma};
            broadcast_length({b_u, b_gamma}, s.nmuscle(), "nmuscle");
            py::array_t<double> out(s.nmuscle());
            for (int i = 0; i < s.nmuscle(); ++i)
              out.mutable_data()[i] = allmin::calcium_rate(s.activation, b_u[i], b_gamma[i]);
            return out;
          },
          py::arg("u"), py::arg("gamma"),
          "(nmuscle,) d gamma/dt = M_H (clamp(u, 0, 1) - gamma) (seed eq. 3), 1/s; u and "
          "gamma scalars or (nmuscle,)")
      .def(
          "activity",
          [](const ModelHandle& s, const Array& gamma, const Array& l_ce) {
            const Broadcast b_gamma{"gamma", gamma}, b_lce{"l_ce", l_ce};
            broadcast_length({b_gamma, b_lce}, s.nmuscle(), "nmuscle");
            py::array_t<double> out(s.nmuscle());
            for (int i = 0; i < s.nmuscle(); ++i)
              out.mutable_data()[i] =
                  allmin::activity(s.activation, b_gamma[i], b_lce[i], s.muscle_params.l_CEopt[i]);
            return out;
          },
          py::arg("gamma"), py::arg("l_ce"),
          "(nmuscle,) activity a = (a0 + w) / (1 + w), w = (gamma rho(l_CE))^nu (seed eq. 4); "
          "gamma and l_ce (m) scalars or (nmuscle,)")
      .def_property_readonly("activation", [](const ModelHandle& s) {
        py::dict d;
        d["rho_model"] = std::string(to_string(s.activation.rho_model));
        d["M_H"] = s.activation.M_H;
        d["a0"] = s.activation.a0;
        d["nu"] = s.activation.nu;
        d["gamma_c"] = s.activation.gamma_c;
        d["rho0"] = s.activation.rho0;
        d["k"] = s.activation.k;
        return d;
      });
}

}  // namespace

void bind_muscles(py::module_& m) {
  ModelClass model_class = m.attr("Model");
  bind_muscle_paths(model_class);
  bind_muscle_dynamics(model_class);
  m.def(
      "mtu_equilibrium",
      [](const ModelHandle& s, const std::string& name, const Array& l_mtu, const Array& a) {
        const allmin::MtuConstants& c = s.muscle_constants[muscle_index(s, name)];
        const Broadcast b_lmtu{"l_mtu", l_mtu}, b_a{"a", a};
        const py::ssize_t n = broadcast_length({b_lmtu, b_a});
        check_activity(b_a, n);
        py::array_t<double> l_ce(n), f_mtu(n), f_pee(n);
        std::vector<std::string> status;
        for (py::ssize_t i = 0; i < n; ++i) {
          const allmin::StaticMtu mtu = allmin::static_mtu(c, b_lmtu[i], b_a[i]);
          l_ce.mutable_data()[i] = mtu.equilibrium.l_CE;
          f_mtu.mutable_data()[i] = mtu.F_MTU;
          f_pee.mutable_data()[i] = mtu.F_PEE;
          status.emplace_back(allmin::to_string(mtu.equilibrium.status));
        }
        py::dict d;
        d["l_CE"] = l_ce;
        d["F_MTU"] = f_mtu;
        d["F_PEE"] = f_pee;
        d["status"] = status;
        return d;
      },
      py::arg("model"), py::arg("name"), py::arg("l_mtu"), py::arg("a"),
      "Static equilibrium of the named MTU at MTU length l_mtu [m] and activity a (scalars or "
      "1-D arrays, broadcast): dict of (n,) arrays l_CE [m], F_MTU and F_PEE [N] (0 with a slack "
      "tendon) and 'status', a list of 'ok', 'tendon_slack' or 'no_equilibrium'. The same "
      "computation as Model.equilibrium_lce and `allmin validate`.");

  m.def("mtu_eval", &mtu_eval, py::arg("model"), py::arg("name"), py::arg("l_ce"), py::arg("l_mtu"),
        py::arg("dl_mtu"), py::arg("a"),
        "Haeufle et al. (2014) MTU of the named muscle: CE length l_ce [m], MTU length l_mtu "
        "[m], MTU velocity dl_mtu [m/s] and activity a (in [0, 1]), each a scalar or a 1-D "
        "array (all 1-D arrays of one length n; scalars are broadcast). Returns a dict of (n,) "
        "arrays (n = 1 if all are scalars): F_MTU, F_SEE, F_PEE, F_CE, F_SDE [N], dl_CE [m/s], "
        "F_isom [1], and 'branch', a list of n strings ('concentric', 'eccentric', "
        "'no_real_root'). KeyError for an unknown muscle, ValueError for bad shapes, non-finite "
        "values or a outside [0, 1].");
}
