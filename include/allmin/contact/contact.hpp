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
// -k_t s - d_t v_t. A sticking contact carries f (da/dt = 0). A sliding one carries mu_k F_n
// along f, and its anchor is dragged along the plane, da/dt = v_t + (k_t / d_t)(s - s_k),
// towards the stretch s_k = s mu_k F_n / (k_t |s|) at which the spring carries the kinetic
// force. Out of contact the anchor follows p (da/dt = dp/dt + (k_t / d_t)(p - a)), so that a
// touch-down starts unstretched.
//
// The mode (ContactData::sliding) is a discrete state held between switching events, with
// hysteresis: a sticking contact starts to slide where |f| rises through mu_s F_n, a sliding
// one sticks again where |f| falls through mu_k F_n (its slip has stopped: then |f| = mu_k F_n
// is the force it carried, so re-sticking is continuous). ContactData::switch_margin is the
// event function, positive until the switch; the simulation locates its zeros (the
// integrators' root finding) and restarts there. A law without this memory (slide exactly
// while |f| > mu_s F_n) drops the force by (mu_s - mu_k) F_n on entering the slide and, the
// spring relaxing, sticks again at once: it chatters on |f| = mu_s F_n with steps of 1e-10 s.
// Out of contact a pair is sliding (it carries nothing, and a touch-down then starts with
// mu_k F_n, which grows from 0).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "allmin/model/data.hpp"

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

// A broken contact rule, naming the entry (`list` "planes", "spheres" or "pairs", `index`) and
// its `field`; what() is "<list>[<index>].<field>: <rule>, got <value>", `rule` the part after
// the colon. Readers of contact descriptions (scenario files, Python dicts) catch it to point
// at the entry in their own terms (a file's line).
class ContactError : public std::invalid_argument {
 public:
  ContactError(std::string list, std::size_t index, std::string field, std::string rule);
  const std::string& list() const { return list_; }
  std::size_t index() const { return index_; }
  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string list_;
  std::size_t index_;
  std::string field_, rule_;
};

// The contact rules, checked in this one place: against `model` (body ids, a vehicle plane
// needs a prescribed root), the sphere and plane indices of the pairs, positive sizes and
// stiffnesses, finite vectors, a rotation matrix for an ellipsoid, mu_kinetic <= mu_static.
// Normalises the plane normals. Throws ContactError (e.g. "spheres[2].radius: must be
// positive, got -0.01").
void validate_contacts(const Model& model, ContactModel& contacts);

// Per pair: the friction mode (an input, held between events), and the results of
// contact_forces.
struct ContactData {
  std::vector<char> sliding;         // the friction mode: 1 sliding (mu_k F_n), 0 sticking
  std::vector<Vec3> force;           // world force on the body at its contact point [N]
  std::vector<double> normal_force;  // F_n [N]
  std::vector<double> penetration;   // d [m] (< 0: apart)
  std::vector<Vec3> point;           // the contact point (deepest point of the body), world
  // Sticking: mu_s F_n - |f|; sliding: |f| - mu_k F_n [N]. The mode switches where it falls
  // through 0 (continuous in the state within a mode).
  std::vector<double> switch_margin;
  explicit ContactData(const ContactModel& contacts);
};

// Contact forces of every pair on the current kinematics (kinematics_position and
// kinematics_velocity; data.root_* for vehicle planes) in the modes out.sliding, added to
// data.body_applied_wrench; writes the anchors' rates and the switch margins.
// anchors and anchor_rates have contacts.nstate() entries.
void contact_forces(const Model& model, const ContactModel& contacts, Data& data, ContactData& out,
                    const double* anchors, double* anchor_rates);

// The modes a law without memory gives at the last contact_forces: sliding out of contact and
// where |f| >= mu_s F_n (a start, or a restart from a given state); evaluate again after it.
void set_friction_modes_from_forces(const ContactModel& contacts, ContactData& out);

// Anchors (in the plane's frame) at the current contact points: a start without tangential
// stretch.
void initial_anchors(const Model& model, const ContactModel& contacts, const Data& data,
                     double* anchors);

}  // namespace allmin
