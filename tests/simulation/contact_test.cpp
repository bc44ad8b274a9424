// Contact: a block on four contact spheres settles at the Hunt-Crossley penetration that
// carries its weight, sticks on an incline flatter than atan(mu_s) and slides on a steeper one
// with the kinetic friction mu_k F_n.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "contact/contact.hpp"
#include "model/load_model.hpp"
#include "simulation/simulation.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

constexpr double kMass = 2, kG = 9.81, kHalf = 0.08, kRadius = 0.01, kHalfHeight = 0.02;

// A free 2 kg block (0.2 x 0.2 x 0.04 m) under gravity tilted by `incline` about the y axis
// (an incline rising along -x), so gravity pulls it along +x.
Model block_model(double incline) {
  std::ostringstream y;
  y.precision(17);
  y << "format: allmin-model/1\nname: block\n"
       "units: {length: m, mass: kg, time: s, force: N, angle: rad}\n"
    << "gravity: [" << kG * std::sin(incline) << ", 0, " << -kG * std::cos(incline) << "]\n"
    << "root: {body: block, mode: free, position: [0, 0, 1]}\n"
       "limit_laws:\n  range_of_motion: {k: 100, d: 0.001, thresholds: range}\n"
       "bodies:\n  - name: block\n    mass: "
    << kMass
    << "\n    geometry: {type: elliptic_cylinder, r_x: 0.1, r_y: 0.1, h_z: 0.04}\n"
       "    com: [0, 0, 0]\njoints: []\n";
  return load_model(test::write_temp("block.yaml", y.str()));
}

ContactModel floor_contacts(const ContactLaw& law) {
  ContactModel c;
  c.planes.push_back({"floor", Vec3::Zero(), Vec3::UnitZ()});
  for (double x : {-kHalf, kHalf}) {
    for (double yy : {-kHalf, kHalf}) {
      c.spheres.push_back({"corner", 0, Vec3(x, yy, -kHalfHeight), kRadius});
      c.pairs.push_back({static_cast<int>(c.spheres.size()) - 1, 0, law});
    }
  }
  return c;
}

// The block at rest with its spheres pressed in by `depth`.
VecX resting_state(const Simulation& sim, double depth) {
  const Model& m = sim.model();
  VecX q = VecX::Zero(m.nq);
  q[2] = kHalfHeight + kRadius - depth;
  q[3] = 1;  // identity quaternion
  return sim.rest_state(q, 0.0);
}

double weight_penetration(const ContactLaw& law, double normal_gravity) {
  // Four spheres share m g_n: k d^n = m g_n / 4.
  return std::pow(kMass * normal_gravity / (4 * law.stiffness), 1 / law.exponent);
}

TEST(Contact, SettlesAtThePenetrationThatCarriesTheWeight) {
  ContactLaw law;
  law.dissipation = 3;
  const Model model = block_model(0);
  IntegratorSettings s;
  s.rtol = s.atol = 1e-9;
  Simulation sim(model, s, {}, floor_contacts(law));
  sim.reset(0, resting_state(sim, 0));  // dropped from just touching
  sim.advance_to(2.0);
  const double expected = weight_penetration(law, kG);
  // The drop oscillates at ~105 rad/s with damping ratio ~0.14 (c = 3 s/m): after 2 s its
  // amplitude is below 1e-20 of the initial 1.3 mm; what remains is the integrator's error.
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(sim.contact_data().penetration[i], expected, 1e-8);
    EXPECT_NEAR(sim.contact_data().normal_force[i], kMass * kG / 4, 1e-4);
  }
}

// Releases the block at rest on an incline with tan = `slope`, at the penetration that carries
// the normal load, and runs it for 1 s: returns the displacement along x.
double slide_on_incline(double slope, const ContactLaw& law, std::vector<char>& sliding) {
  const double incline = std::atan(slope);
  const Model model = block_model(incline);
  IntegratorSettings s;
  s.rtol = s.atol = 1e-9;
  Simulation sim(model, s, {}, floor_contacts(law));
  sim.reset(0, resting_state(sim, weight_penetration(law, kG * std::cos(incline))));
  const double x0 = sim.state()[0];
  sim.advance_to(1.0);
  sliding = sim.contact_data().sliding;
  return sim.state()[0] - x0;
}

TEST(Contact, SticksBelowTheStaticFrictionLimit) {
  ContactLaw law;
  law.mu_static = 0.5;
  law.mu_kinetic = 0.4;
  // tan = 0.3 < mu_k < mu_s. (Released abruptly at tan between mu_k and mu_s, the springs'
  // loading transient and the tipping moment push the rear spheres past mu_s F_n, and the
  // block then slides on at mu_k: a limit of the anchored-spring model, see docs.)
  const double incline = std::atan(0.3);
  std::vector<char> sliding;
  const double dx = slide_on_incline(0.3, law, sliding);
  // Sticking, the block only stretches the tangential springs: m g sin / (4 k_t) = 9e-5 m.
  const double stretch = kMass * kG * std::sin(incline) / (4 * law.tangential_stiffness);
  EXPECT_LT(std::fabs(dx), 2 * stretch);
  for (size_t i = 0; i < 4; ++i) EXPECT_FALSE(sliding[i]);
}

TEST(Contact, SlidesWithKineticFrictionAboveTheLimit) {
  ContactLaw law;
  law.mu_static = 0.5;
  law.mu_kinetic = 0.4;
  const double incline = std::atan(0.7);  // tan > mu_s
  std::vector<char> sliding;
  const double dx = slide_on_incline(0.7, law, sliding);
  // Sliding from rest: x = a t^2 / 2 with a = g (sin - mu_k cos). The friction is exactly
  // mu_k F_n while sliding; the stick phase before it lasts until the springs stretch by
  // mu_s F_n / k_t ~ 1e-4 m, under 1 ms: 1 % covers it.
  const double a = kG * (std::sin(incline) - law.mu_kinetic * std::cos(incline));
  EXPECT_NEAR(dx / (0.5 * a), 1.0, 0.01);
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(sliding[i]);
}

}  // namespace
}  // namespace allmin
