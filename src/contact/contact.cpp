#include "contact/contact.hpp"

#include <cmath>

#include "multibody/applied_loads.hpp"
#include "multibody/kinematics.hpp"

namespace allmin {

ContactData::ContactData(const ContactModel& contacts)
    : force(contacts.pairs.size(), Vec3::Zero()),
      normal_force(contacts.pairs.size(), 0.0),
      penetration(contacts.pairs.size(), 0.0),
      sliding(contacts.pairs.size(), 0) {}

namespace {

// The sphere's point nearest the plane (its lowest point), world.
Vec3 contact_point(const Data& data, const ContactSphere& sphere, const ContactPlane& plane) {
  return data.body_pose[sphere.body].apply(sphere.center) - sphere.radius * plane.normal;
}

}  // namespace

void initial_anchors(const Model&, const ContactModel& contacts, const Data& data,
                     double* anchors) {
  for (size_t i = 0; i < contacts.pairs.size(); ++i) {
    const ContactPair& pair = contacts.pairs[i];
    const ContactPlane& plane = contacts.planes[pair.plane];
    const Vec3 p = contact_point(data, contacts.spheres[pair.sphere], plane);
    Eigen::Map<Vec3>(anchors + 3 * i) = p - plane.normal.dot(p - plane.point) * plane.normal;
  }
}

void contact_forces(const Model& model, const ContactModel& contacts, Data& data, ContactData& out,
                    const double* anchors, double* anchor_rates) {
  for (size_t i = 0; i < contacts.pairs.size(); ++i) {
    const ContactPair& pair = contacts.pairs[i];
    const ContactSphere& sphere = contacts.spheres[pair.sphere];
    const ContactPlane& plane = contacts.planes[pair.plane];
    const ContactLaw& law = pair.law;
    const Vec3& n = plane.normal;
    const Vec3 p = contact_point(data, sphere, plane);
    const Vec3 v = point_velocity(data, sphere.body, p);
    const Vec3 a = Eigen::Map<const Vec3>(anchors + 3 * i);
    Eigen::Map<Vec3> a_rate(anchor_rates + 3 * i);
    const double depth = -n.dot(p - plane.point);
    const Vec3 v_t = v - n.dot(v) * n;
    const Vec3 s = (p - a) - n.dot(p - a) * n;  // tangential stretch
    const double relax = law.tangential_stiffness / law.tangential_damping;
    out.penetration[i] = depth;
    out.sliding[i] = 0;
    if (depth <= 0) {
      out.force[i].setZero();
      out.normal_force[i] = 0;
      a_rate = v_t + relax * s;  // follow the contact point
      continue;
    }
    const double depth_rate = -n.dot(v);
    const double F_n = std::max(
        0.0, law.stiffness * std::pow(depth, law.exponent) * (1 + law.dissipation * depth_rate));
    const Vec3 spring = -law.tangential_stiffness * s - law.tangential_damping * v_t;
    const double spring_norm = spring.norm();
    Vec3 friction = spring;
    a_rate.setZero();
    if (spring_norm > law.mu_static * F_n) {
      // Sliding: kinetic friction along the spring force; drag the anchor towards the stretch
      // that carries it.
      friction =
          spring_norm > 0 ? Vec3(spring * (law.mu_kinetic * F_n / spring_norm)) : Vec3::Zero();
      const double s_norm = s.norm();
      const Vec3 s_kinetic =
          s_norm > 0 ? Vec3(s * (law.mu_kinetic * F_n / (law.tangential_stiffness * s_norm)))
                     : Vec3::Zero();
      a_rate = v_t + relax * (s - s_kinetic);
      out.sliding[i] = 1;
    }
    const Vec3 force = F_n * n + friction;
    out.force[i] = force;
    out.normal_force[i] = F_n;
    apply_force(model, data, sphere.body,
                data.body_pose[sphere.body].R.transpose() * (p - data.body_pose[sphere.body].p),
                force, Frame::world);
  }
}

}  // namespace allmin
