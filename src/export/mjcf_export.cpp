#include "allmin/export/mjcf_export.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "export/export_common.hpp"

namespace allmin {

using export_detail::escape;
using export_detail::num;
using export_detail::nums;

namespace {

// MuJoCo's operating range of the normalised fibre length. With a rigid tendon any range
// gives the same fibre length: lengthrange = l_SEE0 + range * l_CEopt maps it exactly.
constexpr double kRangeLow = 0.5, kRangeHigh = 1.5;

std::string quat(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return nums(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
}

bool is_identity(const Mat3& R) {
  return R == Mat3::Identity();
}

class Writer {
 public:
  Writer(const Model& model, const MjcfOptions& options) : m_(model), options_(options) {}

  std::string write() {
    out_ << "<!-- " << export_detail::comment(m_.name) << ", exported by allmin from "
         << export_detail::comment(m_.source_file)
         << ". Mapping and limits: allmin docs/interop.md. -->\n";
    out_ << "<mujoco model=\"" << escape(m_.name) << "\">\n";
    // Inertias come from <inertial> alone; geoms only draw. Lengthranges are given, so the
    // compiler need not simulate to find them.
    out_ << "  <compiler angle=\"radian\" inertiafromgeom=\"false\">\n"
         << "    <lengthrange mode=\"none\"/>\n  </compiler>\n";
    out_ << "  <option gravity=\"" << nums(m_.gravity) << "\" timestep=\"" << num(options_.timestep)
         << "\" integrator=\"RK4\"/>\n";
    write_assets();
    out_ << "  <worldbody>\n";
    write_body(m_.root_body, -1, 2);
    out_ << "  </worldbody>\n";
    write_tendons();
    write_actuators();
    out_ << "</mujoco>\n";
    return out_.str();
  }

 private:
  const Model& m_;
  const MjcfOptions& options_;
  std::ostringstream out_;

  void indent(int level) { out_ << std::string(2 * level, ' '); }

  // Each elliptic cylinder as a mesh prism (MuJoCo has no elliptic cylinder primitive).
  void write_assets() {
    out_ << "  <asset>\n";
    const int n = options_.cylinder_sides;
    for (int b = 0; b < m_.nbody(); ++b) {
      const EllipticCylinder& g = m_.body_geometry[b];
      out_ << "    <mesh name=\"" << escape(m_.body_names[b]) << "_cylinder\" vertex=\"";
      for (int i = 0; i < 2 * n; ++i) {
        const double angle = 2 * std::numbers::pi * (i % n) / n;
        const double z = i < n ? 0.5 * g.h_z : -0.5 * g.h_z;
        out_ << (i ? "  " : "") << nums(Vec3(g.r_x * std::cos(angle), g.r_y * std::sin(angle), z));
      }
      out_ << "\"/>\n";
    }
    out_ << "  </asset>\n";
  }

  void write_inertial(int b, int level) {
    const Mat3& I = m_.body_inertia[b];
    indent(level);
    out_ << "<inertial pos=\"" << nums(m_.body_com[b]) << "\" mass=\"" << num(m_.body_mass[b])
         << "\" ";
    if (Mat3(I.diagonal().asDiagonal()) == I) {
      out_ << "diaginertia=\"" << nums(I.diagonal()) << "\"/>\n";
      return;
    }
    // Principal moments and axes by Eigen's iterative solver (accurate to rounding).
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
    Mat3 axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    out_ << "diaginertia=\"" << nums(eig.eigenvalues()) << "\" quat=\"" << quat(axes) << "\"/>\n";
  }

  void write_joints(int j, int level) {
    for (int k = 0; k < m_.joint_dofnum[j]; ++k) {
      const int d = m_.joint_dofadr[j] + k;
      indent(level);
      out_ << "<joint name=\"" << escape(m_.dof_names[d]) << "\" type=\"hinge\" axis=\""
           << nums(m_.dof_axis[d]) << "\" range=\"" << num(m_.dof_range_lower[d]) << ' '
           << num(m_.dof_range_upper[d]) << "\"";
      if (m_.dof_limit_lower[d] == m_.dof_limit_upper[d]) {
        // Seed eq. 2 with q_l = q_u is a spring-damper everywhere: exactly MuJoCo's joint
        // stiffness and damping about springref. The range is then no limit (as in ours).
        out_ << " limited=\"false\" stiffness=\"" << num(m_.dof_limit_k[d]) << "\" damping=\""
             << num(m_.dof_limit_d[d]) << "\" springref=\"" << num(m_.dof_limit_lower[d]) << "\"";
      } else {
        // A one-sided compliant limit has no MuJoCo equivalent: MuJoCo's own (soft
        // constraint) limit at the range.
        out_ << " limited=\"true\"";  // thresholds = range (the other law form)
      }
      out_ << "/>\n";
    }
  }

  void write_sites(int b, int level) {
    for (int i = 0; i < m_.nmuscle(); ++i) {
      for (int k = 0; k < m_.muscle_pathnum[i]; ++k) {
        const PathPoint& p = m_.path_points[m_.muscle_pathadr[i] + k];
        if (p.body != b) continue;
        indent(level);
        out_ << "<site name=\"" << escape(export_detail::path_point_name(m_, i, k)) << "\" pos=\""
             << nums(p.center) << "\"";
        if (p.is_fixed()) {
          out_ << " size=\"0.004\"/>\n";
        } else {
          // A deflection ellipse: drawn as a flat ellipsoid; the tendon passes its centre.
          out_ << " type=\"ellipsoid\" size=\"" << num(std::max(p.half_axes.x(), 1e-4)) << ' '
               << num(std::max(p.half_axes.y(), 1e-4)) << " 0.001\"";
          if (!is_identity(p.rotation)) out_ << " quat=\"" << quat(p.rotation) << "\"";
          out_ << "/>\n";
        }
      }
    }
  }

  // Body b, entered through joint j (-1 for the root).
  void write_body(int b, int j, int level) {
    indent(level);
    out_ << "<body name=\"" << escape(m_.body_names[b]) << "\"";
    if (j < 0) {
      out_ << " pos=\"" << nums(m_.root_position) << "\"";
      if (!is_identity(m_.root_rotation)) out_ << " quat=\"" << quat(m_.root_rotation) << "\"";
    } else {
      out_ << " pos=\"" << nums(m_.joint_location[j]) << "\"";
      if (!m_.joint_rotation_identity[j]) out_ << " quat=\"" << quat(m_.joint_rotation[j]) << "\"";
    }
    out_ << ">\n";
    if (j < 0 && m_.root_mode == RootMode::free) {
      indent(level + 1);
      out_ << "<freejoint name=\"" << escape(mjcf_free_joint_name(m_)) << "\"/>\n";
    }
    if (j >= 0) write_joints(j, level + 1);
    write_inertial(b, level + 1);
    const EllipticCylinder& g = m_.body_geometry[b];
    indent(level + 1);
    out_ << "<geom name=\"" << escape(m_.body_names[b]) << "_cylinder\" type=\"mesh\" mesh=\""
         << escape(m_.body_names[b]) << "_cylinder\" pos=\"" << nums(m_.body_com[b]) << "\"";
    if (!is_identity(g.rotation)) out_ << " quat=\"" << quat(g.rotation) << "\"";
    out_ << " contype=\"0\" conaffinity=\"0\" rgba=\"" << nums(m_.body_color[b]) << " 1\"/>\n";
    write_sites(b, level + 1);
    for (int c = 0; c < m_.njoint(); ++c) {
      if (m_.joint_parent[c] == b) write_body(m_.joint_child[c], c, level + 1);
    }
    indent(level);
    out_ << "</body>\n";
  }

  void write_tendons() {
    if (m_.nmuscle() == 0) return;
    out_ << "  <tendon>\n";
    for (int i = 0; i < m_.nmuscle(); ++i) {
      out_ << "    <spatial name=\"" << escape(m_.muscle_names[i]) << "\" width=\"0.003\">\n";
      for (int k = 0; k < m_.muscle_pathnum[i]; ++k) {
        out_ << "      <site site=\"" << escape(export_detail::path_point_name(m_, i, k))
             << "\"/>\n";
      }
      out_ << "    </spatial>\n";
    }
    out_ << "  </tendon>\n";
  }

  // MuJoCo's rigid-tendon muscle with Haeufle et al. (2014)'s numbers (docs/interop.md).
  void write_actuators() {
    if (m_.nmuscle() == 0) return;
    out_ << "  <actuator>\n";
    const double tau =
        1 / m_.activation.M_H;  // Hatze's calcium dynamics, d gamma/dt = M_H (u - gamma)
    for (int i = 0; i < m_.nmuscle(); ++i) {
      const MuscleParameters& p = m_.muscle_params[i];
      // MuJoCo's force-length bump is half its peak halfway between lmin and 1 (and 1 and
      // lmax); its passive force is fpmax / 2 halfway between 1 and lmax (MuJoCo 2.2's
      // mju_muscleBias), where it is matched to our PEE.
      const double lmin = 1 + 2 * export_detail::half_force_strain_ascending(p);
      const double lmax = 1 + 2 * export_detail::half_force_strain_descending(p);
      out_ << "    <muscle name=\"" << escape(m_.muscle_names[i]) << "\" tendon=\""
           << escape(m_.muscle_names[i]) << "\" force=\"" << num(p.F_max) << "\" lengthrange=\""
           << num(p.l_SEE0 + kRangeLow * p.l_CEopt) << ' ' << num(p.l_SEE0 + kRangeHigh * p.l_CEopt)
           << "\" range=\"" << num(kRangeLow) << ' ' << num(kRangeHigh) << "\" lmin=\"" << num(lmin)
           << "\" lmax=\"" << num(lmax) << "\" vmax=\""
           << num(export_detail::max_contraction_velocity(p)) << "\" fpmax=\""
           << num(2 * export_detail::parallel_force(p, 0.5 * (1 + lmax))) << "\" fvmax=\""
           << num(p.F_e) << "\" timeconst=\"" << num(tau) << ' ' << num(tau)
           << "\" ctrllimited=\"true\" ctrlrange=\"0 1\"/>\n";
    }
    out_ << "  </actuator>\n";
  }
};

}  // namespace

std::string mjcf_free_joint_name(const Model& model) {
  return model.body_names[model.root_body] + "_root";
}

std::string to_mjcf(const Model& model, const MjcfOptions& options) {
  if (!(options.timestep > 0)) {
    throw std::invalid_argument("MJCF export: the timestep must be positive, got " +
                                num(options.timestep));
  }
  if (options.cylinder_sides < 3) {
    throw std::invalid_argument("MJCF export: a cylinder needs at least 3 sides");
  }
  return Writer(model, options).write();
}

}  // namespace allmin
