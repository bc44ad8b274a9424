// The compiled, immutable allmin model (seed section 4, "Model parameters").
//
// Built once from a model file by load_model() and never changed afterwards; everything that
// changes during a computation lives in a separate workspace. Per-object data are flat arrays
// indexed by object id (MuJoCo's mjModel layout); ragged data use adr/num pairs. Ids follow the
// order of the model file, so names and indices agree everywhere (result columns, exports, APIs).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "allmin/math/types.hpp"
#include "allmin/model/mtu_constants.hpp"
#include "allmin/model/muscle_parameters.hpp"

namespace allmin {

enum class JointType { revolute, universal, fixed };
enum class RootMode { fixed, prescribed, free };
// Seed eq. 2 thresholds: the DoF's range of motion, or q_l = q_u = 0 (passive-spring form).
enum class LimitThresholds { range, zero };
// Length dependence of the calcium sensitivity rho(l_CE) in the activation dynamics.
enum class RhoModel { rockenfeller_guenther_2018, hatze_1977 };

std::string_view to_string(JointType type);
std::string_view to_string(RootMode mode);
std::string_view to_string(LimitThresholds thresholds);
std::string_view to_string(RhoModel model);

// Homogeneous elliptic cylinder (seed Table 1): radii along the shape's x and y axes, height
// along its z axis. The shape frame is rotated by `rotation` in the body frame and centred on
// the body's centre of mass.
struct EllipticCylinder {
  double r_x = 0, r_y = 0, h_z = 0;
  Mat3 rotation = Mat3::Identity();
};

// Activation dynamics (seed eqs. 3-4; Hatze 1977, Rockenfeller & Guenther 2018).
struct ActivationParameters {
  RhoModel rho_model = RhoModel::rockenfeller_guenther_2018;
  double M_H = 0;      // 1/s
  double a0 = 0;       // basal activity
  double nu = 0;       // exponent
  double gamma_c = 0;  // mol/l
  double rho0 = 0;     // l/mol
  double k = 0;        // Hatze's length-dependence constant (hatze_1977 only)
};

// One point of a muscle path: a deflection ellipse (Hammer et al. 2019) in the local x-y plane
// of `rotation`, on `body`. Origin, insertion and fixed via points have zero half-axes.
struct PathPoint {
  int body = -1;
  Vec3 center = Vec3::Zero();  // in the body frame
  Mat3 rotation = Mat3::Identity();
  Vec2 half_axes = Vec2::Zero();
  bool is_fixed() const { return half_axes.x() == 0 && half_axes.y() == 0; }
};

// A segment of a fixed path between points on two different bodies, copied out of
// path_points so that the hot loop reads one contiguous record per segment.
struct PathSegment {
  int start_body = -1, end_body = -1;
  Vec3 start = Vec3::Zero(), end = Vec3::Zero();  // in the bodies' frames
  int dof_first = 0, dof_count = 0;               // into Model::segment_dofs
};

// A DoF on the tree path between a segment's two bodies: it moves the end point (at_end) or
// the start point.
struct SegmentDof {
  int dof = -1;
  bool at_end = false;
};

struct Model {
  std::string name;
  std::string source_file;  // the file it was loaded from
  Vec3 gravity = Vec3::Zero();

  // Root attachment.
  int root_body = -1;
  RootMode root_mode = RootMode::fixed;
  Vec3 root_position = Vec3::Zero();
  Mat3 root_rotation = Mat3::Identity();
  std::vector<std::string> root_dof_names;  // six names, only for RootMode::free

  // Bodies (nbody), in file order.
  std::vector<std::string> body_names;
  std::vector<int> body_parent;  // parent body id, -1 for the root
  std::vector<int> body_joint;   // id of the joint whose child it is, -1 for the root
  std::vector<double> body_mass;
  std::vector<Vec3> body_com;                 // centre of mass in the body frame
  std::vector<Mat3> body_inertia;             // about the centre of mass, body axes
  std::vector<Mat3> body_principal_axes;      // body_inertia = A diag(d) A^T
  std::vector<Vec3> body_principal_moments;   // d
  std::vector<char> body_principal_identity;  // A is the identity (no rotation needed)
  std::vector<EllipticCylinder> body_geometry;
  std::vector<std::optional<Vec3>> body_distal;  // distal point in the body frame, if defined
  std::vector<Vec3> body_color;
  std::vector<int> body_depth;  // number of joints between the body and the root

  // Joints (njoint), in file order.
  std::vector<std::string> joint_names;
  std::vector<JointType> joint_type;
  std::vector<int> joint_parent;              // parent body id
  std::vector<int> joint_child;               // child body id
  std::vector<Vec3> joint_location;           // joint centre in the parent frame
  std::vector<Mat3> joint_rotation;           // joint frame in the parent frame
  std::vector<char> joint_rotation_identity;  // joint_rotation is exactly the identity
  std::vector<int> joint_dofadr;              // first DoF (velocity) index of the joint
  std::vector<int> joint_dofnum;              // number of DoFs
  std::vector<int> joint_qposadr;             // first position-coordinate index of the joint
  std::vector<int> joint_order;               // joint ids, every parent before its children

  // Degrees of freedom (ndof = nv), in file order; a free root's six come first, ordered
  // [vx, vy, vz, wx, wy, wz] (the root body's linear and angular velocity in its own frame).
  // Positions q have nq entries: a free root takes seven, [x, y, z] in the world and the unit
  // quaternion [w, qx, qy, qz] of its orientation, then one per joint DoF in DoF order.
  int nq = 0, nv = 0;
  std::vector<std::string> dof_names;
  std::vector<int> dof_joint;   // -1 for the free root's DoFs
  std::vector<int> dof_parent;  // nearest DoF towards the root (-1 at the root)
  std::vector<int> dof_order;   // DoF ids, every parent DoF before its children
  std::vector<Vec3> dof_axis;   // unit axis in the frame the DoF rotates about
  // dof_axis as a signed coordinate axis: 1, 2, 3 for +x, +y, +z, -1, -2, -3 for -x, -y, -z,
  // 0 for any other direction (lets kinematics rotate by a cheap column update).
  std::vector<int> dof_axis_code;
  std::vector<double> dof_range_lower, dof_range_upper;  // rad
  std::vector<std::string> dof_limit_law;
  std::vector<double> dof_limit_k, dof_limit_d;          // N m/rad, N m s/rad (seed eq. 2)
  std::vector<double> dof_limit_lower, dof_limit_upper;  // rad, thresholds q_l, q_u

  // Muscle-tendon units (nmuscle), in file order.
  std::vector<std::string> muscle_names;
  std::vector<std::string> muscle_type;  // seed Table 4 abbreviation, may be empty
  MuscleParameterArrays muscle_params;   // one array per parameter (model/muscle_parameters.hpp)
  std::vector<int> muscle_spanadr, muscle_spannum;  // into span_dof
  std::vector<int> span_dof;
  std::vector<int> muscle_pathadr, muscle_pathnum;  // into path_points (origin ... insertion)
  std::vector<PathPoint> path_points;
  // Every DoF of the joints the path crosses (ascending), into muscle_dof: the only DoFs the
  // MTU length can depend on. Superset of the spanned DoFs (a universal joint's other axis).
  std::vector<int> muscle_dofadr, muscle_dofnum;
  std::vector<int> muscle_dof;
  MtuConstantArrays muscle_constants;  // derived from muscle_params once, one array per constant
  // Paths of fixed via points only (all half-axes zero, as in the seed) have fixed segments.
  // Those between two points on one body have a constant length, summed once into
  // muscle_rigid_length; the others are listed here, each with the DoFs on the tree path
  // between its two bodies and whether a DoF moves the segment's end point (1) or its start
  // point (0). muscle_fixed_path is 0 (and the lists empty) for paths with ellipses, whose
  // segments depend on which ellipses deflect (see muscles/muscle_path.cpp).
  std::vector<char> muscle_fixed_path;
  std::vector<double> muscle_rigid_length;
  std::vector<int> muscle_segadr, muscle_segnum;  // into segments
  std::vector<PathSegment> segments;
  std::vector<SegmentDof> segment_dofs;
  ActivationParameters activation;

  int nbody() const { return static_cast<int>(body_names.size()); }
  int njoint() const { return static_cast<int>(joint_names.size()); }
  int ndof() const { return static_cast<int>(dof_names.size()); }
  // Number of leading DoFs that belong to the root (6 for a free root, else 0).
  int root_nv() const { return root_mode == RootMode::free ? 6 : 0; }
  // Number of joint coordinates (one angle per joint DoF): the last entries of q.
  int njoint_coordinates() const { return nv - root_nv(); }
  int nmuscle() const { return static_cast<int>(muscle_names.size()); }
  double total_mass() const;
  // q of the neutral posture: every joint angle zero, a free root at its model pose.
  Eigen::VectorXd neutral_q() const;

  // Id of the named object, or -1.
  int body_id(std::string_view object_name) const;
  int joint_id(std::string_view object_name) const;
  int dof_id(std::string_view object_name) const;
  int muscle_id(std::string_view object_name) const;
};

}  // namespace allmin
