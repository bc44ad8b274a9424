#include "allmin/contact/contact.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "allmin/multibody/applied_loads.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/multibody/root_motion.hpp"

namespace allmin {

ContactData::ContactData(const ContactModel& contacts)
    : sliding(contacts.pairs.size(), 0),
      force(contacts.pairs.size(), Vec3::Zero()),
      normal_force(contacts.pairs.size(), 0.0),
      penetration(contacts.pairs.size(), 0.0),
      point(contacts.pairs.size(), Vec3::Zero()),
      switch_margin(contacts.pairs.size(), 0.0) {}

ContactError::ContactError(std::string list, std::size_t index, std::string field, std::string rule)
    : std::invalid_argument(list + "[" + std::to_string(index) + "]." + field + ": " + rule),
      list_(std::move(list)),
      index_(index),
      field_(std::move(field)),
      rule_(std::move(rule)) {}

namespace {

struct Entry {
  const char* list;
  size_t index;
  const char* field;
};

Entry entry(const char* list, size_t index, const char* field) {
  return {list, index, field};
}

[[noreturn]] void invalid(const Entry& where, double value, const std::string& rule) {
  std::ostringstream message;
  message << rule << ", got " << value;
  throw ContactError(where.list, where.index, where.field, message.str());
}

}  // namespace

void validate_contacts(const Model& model, ContactModel& contacts) {
  for (size_t i = 0; i < contacts.planes.size(); ++i) {
    ContactPlane& plane = contacts.planes[i];
    const double norm = plane.normal.norm();
    if (!(norm > 0) || !std::isfinite(norm))
      invalid(entry("planes", i, "normal"), norm, "must be a nonzero finite vector (its length)");
    if (!plane.point.allFinite())
      invalid(entry("planes", i, "point"), plane.point.norm(), "must be finite");
    plane.normal /= norm;
    if (plane.frame == PlaneFrame::vehicle && model.root_mode != RootMode::prescribed) {
      throw ContactError("planes", i, "frame",
                         "'vehicle' needs a prescribed root (root mode prescribed)");
    }
  }
  for (size_t i = 0; i < contacts.spheres.size(); ++i) {
    const ContactSphere& sphere = contacts.spheres[i];
    if (sphere.body < 0 || sphere.body >= model.nbody())
      invalid(entry("spheres", i, "body"), sphere.body, "must be a body id of the model");
    if (sphere.ellipsoid()) {
      if (!(sphere.radii.minCoeff() > 0) || !sphere.radii.allFinite())
        invalid(entry("spheres", i, "radii"), sphere.radii.minCoeff(),
                "must all be positive (the smallest)");
      if (!sphere.rotation.allFinite() ||
          !(sphere.rotation.transpose() * sphere.rotation).isIdentity(1e-9))
        invalid(entry("spheres", i, "rotation"), sphere.rotation.determinant(),
                "must be a rotation matrix (its determinant)");
    } else if (!(sphere.radius > 0) || !std::isfinite(sphere.radius)) {
      invalid(entry("spheres", i, "radius"), sphere.radius, "must be positive");
    }
    if (!sphere.center.allFinite())
      invalid(entry("spheres", i, "center"), sphere.center.norm(), "must be finite");
  }
  for (size_t i = 0; i < contacts.pairs.size(); ++i) {
    const ContactPair& pair = contacts.pairs[i];
    const ContactLaw& law = pair.law;
    if (pair.sphere < 0 || pair.sphere >= static_cast<int>(contacts.spheres.size()))
      invalid(entry("pairs", i, "sphere"), pair.sphere, "must be a sphere index");
    if (pair.plane < 0 || pair.plane >= static_cast<int>(contacts.planes.size()))
      invalid(entry("pairs", i, "plane"), pair.plane, "must be a plane index");
    const std::pair<const char*, double> positive[] = {
        {"stiffness", law.stiffness},
        {"exponent", law.exponent},
        {"tangential_stiffness", law.tangential_stiffness},
        {"tangential_damping", law.tangential_damping}};
    for (const auto& [name, value] : positive) {
      if (!(value > 0) || !std::isfinite(value))
        invalid(entry("pairs", i, name), value, "must be positive");
    }
    const std::pair<const char*, double> non_negative[] = {{"dissipation", law.dissipation},
                                                           {"mu_static", law.mu_static},
                                                           {"mu_kinetic", law.mu_kinetic}};
    for (const auto& [name, value] : non_negative) {
      if (!(value >= 0) || !std::isfinite(value))
        invalid(entry("pairs", i, name), value, "must be >= 0");
    }
    if (law.mu_kinetic > law.mu_static)
      invalid(entry("pairs", i, "mu_kinetic"), law.mu_kinetic, "must not exceed mu_static");
  }
}

namespace {

// The planes' frames in the world: the identity, or the vehicle frame of a prescribed root
// (computed once per call for all the vehicle's planes).
class PlaneFrames {
 public:
  PlaneFrames(const Model& model, const Data& data)
      : vehicle_(model.root_mode == RootMode::prescribed ? vehicle_pose(model, data)
                                                         : Transform{}) {}
  const Transform& operator()(const ContactPlane& plane) const {
    return plane.frame == PlaneFrame::vehicle ? vehicle_ : world_;
  }

 private:
  Transform vehicle_, world_;
};

// The velocity of the plane frame's material point at world point p.
Vec3 plane_frame_velocity(const Data& data, const ContactPlane& plane, const Vec3& p) {
  if (plane.frame == PlaneFrame::world) return Vec3::Zero();
  return data.root_velocity.tail<3>() + data.root_velocity.head<3>().cross(p);
}

// The body's point deepest below the plane (world normal n): for a sphere c - r n; for an
// ellipsoid x = c + Q E u (|u| = 1, Q its axes in the world, E = diag(radii)) the minimiser
// of n.x, c - Q E^2 Q^T n / |E Q^T n|.
Vec3 contact_point(const Data& data, const ContactSphere& sphere, const Vec3& n) {
  const Transform& pose = data.body_pose[sphere.body];
  const Vec3 c = pose.apply(sphere.center);
  if (!sphere.ellipsoid()) return c - sphere.radius * n;
  const Mat3 Q = pose.R * sphere.rotation;
  const Vec3 En = sphere.radii.cwiseProduct(Q.transpose() * n);
  return c - Q * sphere.radii.cwiseProduct(En) / En.norm();
}

// d^n; the Hertz exponent 1.5 as d sqrt(d), a fraction of pow's cost (within 1 ulp of it).
double power(double d, double n) {
  return n == 1.5 ? d * std::sqrt(d) : std::pow(d, n);
}

}  // namespace

void initial_anchors(const Model& model, const ContactModel& contacts, const Data& data,
                     double* anchors) {
  const PlaneFrames plane_frame(model, data);
  for (size_t i = 0; i < contacts.pairs.size(); ++i) {
    const ContactPair& pair = contacts.pairs[i];
    const ContactPlane& plane = contacts.planes[pair.plane];
    const Transform& frame = plane_frame(plane);
    const Vec3 n = frame.R * plane.normal;
    // The contact point in the plane's frame, projected onto the plane.
    const Vec3 p =
        frame.R.transpose() * (contact_point(data, contacts.spheres[pair.sphere], n) - frame.p);
    Eigen::Map<Vec3>(anchors + 3 * i) = p - plane.normal.dot(p - plane.point) * plane.normal;
  }
}

void contact_forces(const Model& model, const ContactModel& contacts, Data& data, ContactData& out,
                    const double* anchors, double* anchor_rates) {
  const PlaneFrames plane_frame(model, data);
  for (size_t i = 0; i < contacts.pairs.size(); ++i) {
    const ContactPair& pair = contacts.pairs[i];
    const ContactSphere& sphere = contacts.spheres[pair.sphere];
    const ContactPlane& plane = contacts.planes[pair.plane];
    const ContactLaw& law = pair.law;
    // World quantities; the anchor and its rate live in the plane's frame.
    const Transform& frame = plane_frame(plane);
    const Vec3 n = frame.R * plane.normal;
    const Vec3 p = contact_point(data, sphere, n);
    const Vec3 v = point_velocity(data, sphere.body, p) - plane_frame_velocity(data, plane, p);
    const Vec3 a = frame.apply(Eigen::Map<const Vec3>(anchors + 3 * i));
    Eigen::Map<Vec3> a_rate(anchor_rates + 3 * i);
    const double depth = -n.dot(p - frame.apply(plane.point));
    const Vec3 v_t = v - n.dot(v) * n;
    const Vec3 s = (p - a) - n.dot(p - a) * n;  // tangential stretch
    const double relax = law.tangential_stiffness / law.tangential_damping;
    const bool sliding = out.sliding[i] != 0;
    out.penetration[i] = depth;
    out.point[i] = p;
    const double depth_rate = -n.dot(v);
    const double F_n = depth <= 0 ? 0.0
                                  : std::max(0.0, law.stiffness * power(depth, law.exponent) *
                                                      (1 + law.dissipation * depth_rate));
    const Vec3 spring = -law.tangential_stiffness * s - law.tangential_damping * v_t;
    const double spring_norm = spring.norm();
    out.switch_margin[i] =
        sliding ? spring_norm - law.mu_kinetic * F_n : law.mu_static * F_n - spring_norm;
    if (depth <= 0) {
      out.force[i].setZero();
      out.normal_force[i] = 0;
      a_rate = frame.R.transpose() * (v_t + relax * s);  // follow the contact point
      continue;
    }
    Vec3 friction = spring;
    a_rate.setZero();
    if (sliding) {
      // Kinetic friction along the spring force; drag the anchor towards the stretch that
      // carries it.
      friction =
          spring_norm > 0 ? Vec3(spring * (law.mu_kinetic * F_n / spring_norm)) : Vec3::Zero();
      const double s_norm = s.norm();
      const Vec3 s_kinetic =
          s_norm > 0 ? Vec3(s * (law.mu_kinetic * F_n / (law.tangential_stiffness * s_norm)))
                     : Vec3::Zero();
      a_rate = frame.R.transpose() * (v_t + relax * (s - s_kinetic));
    }
    const Vec3 force = F_n * n + friction;
    out.force[i] = force;
    out.normal_force[i] = F_n;
    apply_force(model, data, sphere.body,
                data.body_pose[sphere.body].R.transpose() * (p - data.body_pose[sphere.body].p),
                force, Frame::world);
  }
}

void set_friction_modes_from_forces(const ContactModel& contacts, ContactData& out) {
  for (size_t i = 0; i < contacts.pairs.size(); ++i) {
    const ContactLaw& law = contacts.pairs[i].law;
    const double F_n = out.normal_force[i];
    const double spring_norm = out.sliding[i] ? out.switch_margin[i] + law.mu_kinetic * F_n
                                              : law.mu_static * F_n - out.switch_margin[i];
    // At |f| = mu_s F_n exactly (a frictionless pair at rest) the margin would start at 0,
    // where the root finder cannot see it fall: sliding.
    out.sliding[i] = out.penetration[i] <= 0 || spring_norm >= law.mu_static * F_n;
  }
}

}  // namespace allmin
