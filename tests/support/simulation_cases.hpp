// Whole-model runs for integrator tests and benchmarks:
// - arm flexion: the bundled model (pelvis fixed), EF_r fully stimulated from rest, 0.2 s;
// - a seated occupant, until the braking scenario exists: the bundled model with a free
//   pelvis, hips and knees flexed 90 degrees, ten contact spheres on seat, backrest and floor,
//   and the vehicle's 1 g deceleration as a forward component of gravity (constant: the 0.5 s
//   of the braking pulse), every muscle at a low stimulation.
#pragma once

#include <algorithm>
#include <limits>
#include <string>

#include "allmin/contact/contact.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/model_file/parse_model.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/simulation/simulation.hpp"
#include "test_environment.hpp"

namespace allmin::test {

inline Model seated_occupant_model(double deceleration_g = 1.0) {
  ModelSpec spec = parse_model_yaml(bundled_model_path());
  spec.root_mode = RootMode::free;
  spec.gravity = Vec3(9.81 * deceleration_g, 0, -9.81);  // x forward: thrown forward
  return compile_model(spec);
}

// q of the seated posture (free root at the model's root position, upright).
inline VecX seated_posture(const Model& model) {
  VecX q = VecX::Zero(model.nq);
  q.head<3>() = model.root_position;
  q[3] = 1;
  const int root_nq = model.nq - model.njoint_coordinates();
  const auto set = [&](const char* dof, double degrees) {
    q[root_nq + model.dof_id(dof) - model.root_nv()] = degrees * 3.14159265358979323846 / 180;
  };
  for (const char* hip : {"hip_r_flex_ext", "hip_l_flex_ext"}) set(hip, -90);
  for (const char* knee : {"knee_r_flex_ext", "knee_l_flex_ext"}) set(knee, 90);
  return q;
}

// Seat (z up), backrest (x forward) and floor, each placed so that its lowest (rearmost)
// sphere just touches it in `q`.
inline ContactModel seated_contacts(const Model& model, const VecX& q) {
  ContactModel c;
  struct Sphere {
    const char* body;
    Vec3 center;
    double radius;
    int plane;  // 0 seat, 1 backrest, 2 floor
  };
  const Sphere spheres[] = {
      // The thighs' -x points down once the hips are flexed.
      {"pelvis", {-0.06, 0.08, -0.05}, 0.08, 0}, {"pelvis", {-0.06, -0.08, -0.05}, 0.08, 0},
      {"thigh_r", {-0.05, 0, -0.15}, 0.08, 0},   {"thigh_r", {-0.05, 0, -0.33}, 0.07, 0},
      {"thigh_l", {-0.05, 0, -0.15}, 0.08, 0},   {"thigh_l", {-0.05, 0, -0.33}, 0.07, 0},
      {"spine", {-0.1, 0, 0.1}, 0.06, 1},        {"spine", {-0.1, 0, 0.3}, 0.06, 1},
      {"foot_r", {0, 0, -0.03}, 0.03, 2},        {"foot_l", {0, 0, -0.03}, 0.03, 2}};
  c.planes = {{"seat", Vec3::Zero(), Vec3::UnitZ()},
              {"backrest", Vec3::Zero(), Vec3::UnitX()},
              {"floor", Vec3::Zero(), Vec3::UnitZ()}};
  Data data(model);
  kinematics_position(model, data, q);
  double lowest[3] = {std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
  for (const Sphere& s : spheres) {
    const int body = model.body_id(s.body);
    const Vec3 center = data.body_pose[body].apply(s.center);
    const Vec3& n = c.planes[s.plane].normal;
    lowest[s.plane] = std::min(lowest[s.plane], n.dot(center) - s.radius);
    c.spheres.push_back({s.body, body, s.center, s.radius});
    c.pairs.push_back({static_cast<int>(c.spheres.size()) - 1, s.plane, ContactLaw{}});
  }
  for (int p = 0; p < 3; ++p) c.planes[p].point = lowest[p] * c.planes[p].normal;
  return c;
}

struct SimulationCase {
  const char* name;
  Model model;
  ContactModel contacts;
  VecX y0;
  VecX excitation;
  double duration;
};

// EF_r fully stimulated from rest for 0.12 s: the elbow flexes about 100 deg, short of its
// flexion stop (reached at about 0.15 s), so the cases measure the smooth dynamics.
inline SimulationCase arm_flexion_case() {
  SimulationCase c{"arm flexion", load_model(bundled_model_path()), {}, {}, {}, 0.12};
  Simulation sim(c.model);
  c.y0 = sim.rest_state(VecX::Zero(c.model.nq), 0.01);
  c.excitation = VecX::Constant(c.model.nmuscle(), 0.01);
  c.excitation[c.model.muscle_id("EF_r")] = 1.0;
  return c;
}

inline SimulationCase seated_occupant_case() {
  SimulationCase c{"seated occupant, 1 g", seated_occupant_model(), {}, {}, {}, 0.5};
  const VecX q = seated_posture(c.model);
  c.contacts = seated_contacts(c.model, q);
  Simulation sim(c.model, environment({}, c.contacts));
  c.y0 = sim.rest_state(q, 0.01);
  c.excitation = VecX::Constant(c.model.nmuscle(), 0.01);
  return c;
}

// Runs a case; returns the joint coordinates every 10 ms (a free root's seven coordinates
// left out) and the integrator's counts.
inline std::vector<VecX> run_case(const SimulationCase& c, const IntegratorSettings& settings,
                                  IntegratorStats* stats = nullptr) {
  Simulation sim(c.model, environment(settings, c.contacts));
  sim.excitation() = c.excitation;
  sim.reset(0, c.y0);
  std::vector<VecX> q;
  const int joints = c.model.njoint_coordinates();
  const int outputs = static_cast<int>(c.duration / 0.01 + 0.5);
  for (int k = 1; k <= outputs; ++k)
    q.push_back(sim.advance_to(0.01 * k).segment(c.model.nq - joints, joints));
  if (stats) *stats = sim.stats();
  return q;
}

inline double max_difference(const std::vector<VecX>& a, const std::vector<VecX>& b) {
  double e = 0;
  for (size_t k = 0; k < a.size(); ++k) e = std::max(e, (a[k] - b[k]).cwiseAbs().maxCoeff());
  return e;
}

}  // namespace allmin::test
