#include "allmin/export/osim_export.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "allmin/export/mjcf_export.hpp"
#include "export/export_common.hpp"

namespace allmin {

using export_detail::escape;
using export_detail::num;
using export_detail::nums;

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// OpenSim's <orientation>: body-fixed X-Y-Z Euler angles, R = Rx(a) Ry(b) Rz(c).
std::string euler_xyz(const Mat3& R) {
  if (R == Mat3::Identity()) return "0 0 0";
  return nums(R.eulerAngles(0, 1, 2));
}

// A unit vector perpendicular to `a`.
Vec3 perpendicular(const Vec3& a) {
  const Vec3 helper = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return a.cross(helper).normalized();
}

class Writer {
 public:
  explicit Writer(const Model& model) : m_(model) {}

  std::string write() {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
         << "<!-- " << export_detail::comment(m_.name) << ", exported by allmin from "
         << export_detail::comment(m_.source_file)
         << ". Mapping and limits: allmin docs/interop.md. -->\n"
         << "<OpenSimDocument Version=\"40000\">\n"
         << "  <Model name=\"" << escape(m_.name) << "\">\n"
         << "    <credits>allmin model (Walter et al.), exported by allmin</credits>\n"
         << "    <length_units>meters</length_units>\n"
         << "    <force_units>N</force_units>\n"
         << "    <gravity>" << nums(m_.gravity) << "</gravity>\n"
         << "    <Ground name=\"ground\"/>\n";
    write_bodies();
    write_joints();
    write_forces();
    out_ << "  </Model>\n</OpenSimDocument>\n";
    return out_.str();
  }

 private:
  const Model& m_;
  std::ostringstream out_;

  std::string body_path(int b) const { return "/bodyset/" + escape(m_.body_names[b]); }

  void write_bodies() {
    out_ << "    <BodySet name=\"bodyset\">\n      <objects>\n";
    for (int b = 0; b < m_.nbody(); ++b) {
      const std::string name = escape(m_.body_names[b]);
      const EllipticCylinder& g = m_.body_geometry[b];
      const Mat3& I = m_.body_inertia[b];
      // OpenSim has no elliptic cylinder: an ellipsoid with the same half-extents, drawn in
      // a frame at the centre of mass turned like the shape.
      out_ << "        <Body name=\"" << name << "\">\n"
           << "          <components>\n"
           << "            <PhysicalOffsetFrame name=\"" << name << "_cylinder_frame\">\n"
           << "              <socket_parent>" << body_path(b) << "</socket_parent>\n"
           << "              <translation>" << nums(m_.body_com[b]) << "</translation>\n"
           << "              <orientation>" << euler_xyz(g.rotation) << "</orientation>\n"
           << "              <attached_geometry>\n"
           << "                <Ellipsoid name=\"" << name << "_cylinder\">\n"
           << "                  <socket_frame>..</socket_frame>\n"
           << "                  <Appearance><color>" << nums(m_.body_color[b])
           << "</color></Appearance>\n"
           << "                  <radii>" << nums(Vec3(g.r_x, g.r_y, 0.5 * g.h_z)) << "</radii>\n"
           << "                </Ellipsoid>\n"
           << "              </attached_geometry>\n"
           << "            </PhysicalOffsetFrame>\n"
           << "          </components>\n"
           << "          <mass>" << num(m_.body_mass[b]) << "</mass>\n"
           << "          <mass_center>" << nums(m_.body_com[b]) << "</mass_center>\n"
           << "          <inertia>"
           << nums((Eigen::VectorXd(6) << I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2))
                       .finished())
           << "</inertia>\n"
           << "        </Body>\n";
    }
    out_ << "      </objects>\n    </BodySet>\n";
  }

  void write_offset_frames(const std::string& parent_name, const std::string& parent_path,
                           const Vec3& location, const Mat3& rotation,
                           const std::string& child_name, const std::string& child_path) {
    out_ << "          <frames>\n"
         << "            <PhysicalOffsetFrame name=\"" << parent_name << "_offset\">\n"
         << "              <socket_parent>" << parent_path << "</socket_parent>\n"
         << "              <translation>" << nums(location) << "</translation>\n"
         << "              <orientation>" << euler_xyz(rotation) << "</orientation>\n"
         << "            </PhysicalOffsetFrame>\n"
         << "            <PhysicalOffsetFrame name=\"" << child_name << "_offset\">\n"
         << "              <socket_parent>" << child_path << "</socket_parent>\n"
         << "              <translation>0 0 0</translation>\n"
         << "              <orientation>0 0 0</orientation>\n"
         << "            </PhysicalOffsetFrame>\n"
         << "          </frames>\n";
  }

  void write_sockets(const std::string& parent_name, const std::string& child_name) {
    out_ << "          <socket_parent_frame>" << parent_name << "_offset</socket_parent_frame>\n"
         << "          <socket_child_frame>" << child_name << "_offset</socket_child_frame>\n";
  }

  void write_coordinate(const std::string& name, double value, double lower, double upper) {
    out_ << "            <Coordinate name=\"" << escape(name) << "\">\n"
         << "              <default_value>" << num(value) << "</default_value>\n"
         << "              <default_speed_value>0</default_speed_value>\n";
    if (std::isfinite(lower) && std::isfinite(upper)) {
      out_ << "              <range>" << num(lower) << ' ' << num(upper) << "</range>\n";
    }
    // Not clamped: the limits are the compliant forces of the ForceSet, as in the seed.
    out_ << "              <clamped>false</clamped>\n"
         << "              <locked>false</locked>\n"
         << "            </Coordinate>\n";
  }

  void write_root() {
    const std::string root = escape(m_.body_names[m_.root_body]);
    const std::string name = escape(mjcf_free_joint_name(m_));
    const bool free = m_.root_mode == RootMode::free;
    out_ << "        <" << (free ? "FreeJoint" : "WeldJoint") << " name=\"" << name << "\">\n";
    write_sockets("ground", root);
    if (free) {
      // FreeJoint's coordinates: body-fixed X-Y-Z rotations, then translations in ground;
      // the model's root DoF names are [tx, ty, tz, rx, ry, rz].
      const Vec3 angles = m_.root_rotation.eulerAngles(0, 1, 2);
      const auto& n = m_.root_dof_names;
      constexpr double kInf = std::numeric_limits<double>::infinity();
      out_ << "          <coordinates>\n";
      for (int i = 0; i < 3; ++i) write_coordinate(n[3 + i], angles[i], -kInf, kInf);
      for (int i = 0; i < 3; ++i) write_coordinate(n[i], m_.root_position[i], -kInf, kInf);
      out_ << "          </coordinates>\n";
      write_offset_frames("ground", "/ground", Vec3::Zero(), Mat3::Identity(), root,
                          body_path(m_.root_body));
    } else {
      // A prescribed root is welded at its pose at t = 0 (its motion belongs to a scenario).
      write_offset_frames("ground", "/ground", m_.root_position, m_.root_rotation, root,
                          body_path(m_.root_body));
    }
    out_ << "        </" << (free ? "FreeJoint" : "WeldJoint") << ">\n";
  }

  void write_transform_axis(const char* name, const std::string& coordinate, const Vec3& axis) {
    out_ << "            <TransformAxis name=\"" << name << "\">\n"
         << "              <coordinates>" << coordinate << "</coordinates>\n"
         << "              <axis>" << nums(axis) << "</axis>\n";
    if (coordinate.empty()) {
      out_ << "              <Constant name=\"function\"><value>0</value></Constant>\n";
    } else {
      out_ << "              <LinearFunction name=\"function\"><coefficients>1 0</coefficients>"
              "</LinearFunction>\n";
    }
    out_ << "            </TransformAxis>\n";
  }

  void write_joints() {
    out_ << "    <JointSet name=\"jointset\">\n      <objects>\n";
    write_root();
    for (int j = 0; j < m_.njoint(); ++j) {  // file order: coordinates in DoF order
      const std::string name = escape(m_.joint_names[j]);
      const std::string parent = escape(m_.body_names[m_.joint_parent[j]]);
      const std::string child = escape(m_.body_names[m_.joint_child[j]]);
      const int n = m_.joint_dofnum[j], d0 = m_.joint_dofadr[j];
      const char* type = n == 0 ? "WeldJoint" : "CustomJoint";
      out_ << "        <" << type << " name=\"" << name << "\">\n";
      write_sockets(parent, child);
      if (n > 0) {
        out_ << "          <coordinates>\n";
        for (int k = 0; k < n; ++k) {
          write_coordinate(m_.dof_names[d0 + k], 0, m_.dof_range_lower[d0 + k],
                           m_.dof_range_upper[d0 + k]);
        }
        out_ << "          </coordinates>\n";
      }
      write_offset_frames(parent, body_path(m_.joint_parent[j]), m_.joint_location[j],
                          m_.joint_rotation[j], child, body_path(m_.joint_child[j]));
      if (n > 0) {
        // Body-fixed sequence: rotation2 turns about its axis in the frame rotation1 turned,
        // as the model file's universal joint does; rotation3 completes a basis, held at 0.
        const Vec3 a1 = m_.dof_axis[d0];
        const Vec3 a2 = n == 2 ? m_.dof_axis[d0 + 1] : perpendicular(a1);
        out_ << "          <SpatialTransform>\n";
        write_transform_axis("rotation1", escape(m_.dof_names[d0]), a1);
        write_transform_axis("rotation2", n == 2 ? escape(m_.dof_names[d0 + 1]) : "", a2);
        write_transform_axis("rotation3", "", a1.cross(a2).normalized());
        write_transform_axis("translation1", "", Vec3::UnitX());
        write_transform_axis("translation2", "", Vec3::UnitY());
        write_transform_axis("translation3", "", Vec3::UnitZ());
        out_ << "          </SpatialTransform>\n";
      }
      out_ << "        </" << type << ">\n";
    }
    out_ << "      </objects>\n    </JointSet>\n";
  }

  // Seed eq. 2 per DoF: a spring-damper everywhere (q_l = q_u) or one-sided beyond the
  // thresholds (CoordinateLimitForce, whose stiffness and limits are per degree).
  void write_limit(int d) {
    const std::string dof = escape(m_.dof_names[d]);
    const double k = m_.dof_limit_k[d], c = m_.dof_limit_d[d];
    if (m_.dof_limit_lower[d] == m_.dof_limit_upper[d]) {
      out_ << "        <SpringGeneralizedForce name=\"" << dof << "_limit\">\n"
           << "          <coordinate>" << dof << "</coordinate>\n"
           << "          <stiffness>" << num(k) << "</stiffness>\n"
           << "          <rest_length>" << num(m_.dof_limit_lower[d]) << "</rest_length>\n"
           << "          <viscosity>" << num(c) << "</viscosity>\n"
           << "        </SpringGeneralizedForce>\n";
      return;
    }
    out_ << "        <CoordinateLimitForce name=\"" << dof << "_limit\">\n"
         << "          <coordinate>" << dof << "</coordinate>\n"
         << "          <upper_stiffness>" << num(k / kDegPerRad) << "</upper_stiffness>\n"
         << "          <upper_limit>" << num(m_.dof_limit_upper[d] * kDegPerRad)
         << "</upper_limit>\n"
         << "          <lower_stiffness>" << num(k / kDegPerRad) << "</lower_stiffness>\n"
         << "          <lower_limit>" << num(m_.dof_limit_lower[d] * kDegPerRad)
         << "</lower_limit>\n"
         << "          <damping>" << num(c / kDegPerRad) << "</damping>\n"
         << "          <transition>0.1</transition>\n"
         << "        </CoordinateLimitForce>\n";
  }

  void write_muscle(int i) {
    const MuscleParameters& p = m_.muscle_params[i];
    const std::string name = escape(m_.muscle_names[i]);
    // Thelen's Gaussian force-length curve exp(-(l - 1)^2 / KshapeActive) with its half-force
    // width the mean of Haeufle's ascending and descending half-force widths.
    const double half = 0.5 * (export_detail::half_force_strain_descending(p) -
                               export_detail::half_force_strain_ascending(p));
    const double kshape_active = half * half / std::log(2.0);
    // Passive strain at which the PEE force reaches F_max.
    const double passive_strain =
        p.L_PEE0 + (p.dW_des + 1 - p.L_PEE0) * std::pow(1 / p.F_PEE, 1 / p.nu_PEE) - 1;
    const double tau = 1 / m_.activation.M_H;
    out_ << "        <Thelen2003Muscle name=\"" << name << "\">\n"
         << "          <min_control>0</min_control>\n"
         << "          <max_control>1</max_control>\n"
         << "          <GeometryPath name=\"geometrypath\">\n"
         << "            <PathPointSet>\n              <objects>\n";
    for (int k = 0; k < m_.muscle_pathnum[i]; ++k) {
      const PathPoint& point = m_.path_points[m_.muscle_pathadr[i] + k];
      // A deflection ellipse becomes a fixed point at its centre (exact for zero half-axes).
      out_ << "                <PathPoint name=\""
           << escape(export_detail::path_point_name(m_, i, k)) << "\">\n"
           << "                  <socket_parent_frame>" << body_path(point.body)
           << "</socket_parent_frame>\n"
           << "                  <location>" << nums(point.center) << "</location>\n"
           << "                </PathPoint>\n";
    }
    out_ << "              </objects>\n            </PathPointSet>\n"
         << "          </GeometryPath>\n"
         << "          <max_isometric_force>" << num(p.F_max) << "</max_isometric_force>\n"
         << "          <optimal_fiber_length>" << num(p.l_CEopt) << "</optimal_fiber_length>\n"
         << "          <tendon_slack_length>" << num(p.l_SEE0) << "</tendon_slack_length>\n"
         << "          <pennation_angle_at_optimal>0</pennation_angle_at_optimal>\n"
         << "          <max_contraction_velocity>"
         << num(export_detail::max_contraction_velocity(p)) << "</max_contraction_velocity>\n"
         << "          <activation_time_constant>" << num(tau) << "</activation_time_constant>\n"
         << "          <deactivation_time_constant>" << num(tau)
         << "</deactivation_time_constant>\n"
         << "          <FmaxTendonStrain>" << num(export_detail::tendon_strain_at_max_force(p))
         << "</FmaxTendonStrain>\n"
         << "          <FmaxMuscleStrain>" << num(passive_strain) << "</FmaxMuscleStrain>\n"
         << "          <KshapeActive>" << num(kshape_active) << "</KshapeActive>\n"
         << "          <KshapePassive>4</KshapePassive>\n"
         << "          <Af>" << num(p.A_rel0) << "</Af>\n"
         << "          <Flen>" << num(p.F_e) << "</Flen>\n"
         << "          <minimum_activation>" << num(m_.activation.a0) << "</minimum_activation>\n"
         << "        </Thelen2003Muscle>\n";
  }

  void write_forces() {
    out_ << "    <ForceSet name=\"forceset\">\n      <objects>\n";
    for (int i = 0; i < m_.nmuscle(); ++i) write_muscle(i);
    for (int d = m_.root_nv(); d < m_.nv; ++d) write_limit(d);
    out_ << "      </objects>\n    </ForceSet>\n";
  }
};

}  // namespace

std::string to_osim(const Model& model) {
  return Writer(model).write();
}

}  // namespace allmin
