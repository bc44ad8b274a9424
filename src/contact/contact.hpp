// Contact of the body with its environment (seed section 1: "forces due to contact of the body
// to the environment"): spheres and ellipsoids fixed to bodies against planes (seat, backrest,
// floor, a wall) fixed in the world or in the vehicle, the moving frame of a prescribed root.
// Everything below is computed in the plane's frame, so a plane that moves with the vehicle
// sees the body's motion relative to it (and its anchors stay on it).
//
// Normal force, Hunt & Crossley (1975): F_n = k d^n (1 + c d'), d the penetration and d' its
// rate, clamped at 0 (no adhesion).
//
// Friction, an anchored tangential spring-damper with stick-slip. Each contact has an anchor
// point a on the plane (3 states, in the plane's frame), the tangential stretch is s = P(p - a) (P
// the projection onto the plane, p the body's deepest point) and the spring-damper force is f =
// -k_t s - d_t v_t. While |f| <= mu_s F_n the contact sticks (da/dt = 0). Beyond that it slides:
// the friction force is mu_k F_n along f, and the anchor is dragged along the plane, da/dt = v_t +
// (k_t / d_t)(s - s_k), towards the stretch s_k = s mu_k F_n / (k_t |s|) at which the spring
// carries the kinetic force. Out of contact the anchor follows p (da/dt = dp/dt + (k_t / d_t)(p -
// a)), so that a touch-down starts unstretched.
#pragma once

#include <string>
#include <vector>

#include "model/data.hpp"

namespace allmin {

enum class PlaneFrame { world, vehicle };

struct ContactPlane {
  std::string name;
  Vec3 point = Vec3::Zero();    // in `frame`
  Vec3 normal = Vec3::UnitZ();  // in `frame`, unit, pointing out of the solid
  // vehicle: the plane rides on the prescribed root frame (data.root_pose, root_velocity);
  // only for a model whose root mode is prescribed.
  PlaneFrame frame = PlaneFrame::world;
};

// A sphere (radii all equal to `radius`) or an ellipsoid with semi-axes `radii` along the
// axes of the body frame rotated by `rotation`.
struct ContactSphere {
  std::string name;
  int body = -1;
  Vec3 center = Vec3::Zero();        // body frame
  double radius = 0;                 // a sphere's radius (used when radii is zero)
  Vec3 radii = Vec3::Zero();         // an ellipsoid's semi-axes (all positive), else zero
  Mat3 rotation = Mat3::Identity();  // ellipsoid axes in the body frame
  bool ellipsoid() const { return radii.x() > 0; }
};

struct ContactLaw {
  double stiffness = 1e5;    // k [N/m^n]
  double exponent = 1.5;     // n (1.5: Hertz)
  double dissipation = 1.0;  // c [s/m]
  double mu_static = 0.9, mu_kinetic = 0.8;
  double tangential_stiffness = 2e4;  // k_t [N/m]
  double tangential_damping = 200;    // d_t [N s/m]
};

struct ContactPair {
  int sphere = -1, plane = -1;
  ContactLaw law;
};

// The environment: immutable during a simulation.
struct ContactModel {
  std::vector<ContactPlane> planes;
  std::vector<ContactSphere> spheres;
  std::vector<ContactPair> pairs;
  int nstate() const { return 3 * static_cast<int>(pairs.size()); }  // anchors
};

// Checks a contact model against `model` and normalises the plane normals. Throws
// std::invalid_argument naming the offending entry and field (e.g. "spheres[2].radius: must
// be positive, got -0.01").
void validate_contacts(const Model& model, ContactModel& contacts);

// Per pair, for output (filled by contact_forces).
struct ContactData {
  std::vector<Vec3> force;           // world force on the body at its contact point [N]
  std::vector<double> normal_force;  // F_n [N]
  std::vector<double> penetration;   // d [m] (< 0: apart)
  std::vector<char> sliding;         // friction at its kinetic limit
  std::vector<Vec3> point;           // the contact point (deepest point of the body), world
  explicit ContactData(const ContactModel& contacts);
};

// Contact forces of every pair on the current kinematics (kinematics_position and
// kinematics_velocity; data.root_* for vehicle planes), added to data.body_applied_wrench;
// writes the anchors' rates.
// anchors and anchor_rates have contacts.nstate() entries.
void contact_forces(const Model& model, const ContactModel& contacts, Data& data, ContactData& out,
                    const double* anchors, double* anchor_rates);

// Anchors (in the plane's frame) at the current contact points: a start without tangential
// stretch.
void initial_anchors(const Model& model, const ContactModel& contacts, const Data& data,
                     double* anchors);

}  // namespace allmin
