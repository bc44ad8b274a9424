// Contact: a block on four contact spheres settles at the Hunt-Crossley penetration that
// carries its weight, sticks on an incline flatter than atan(mu_s) and slides on a steeper one
// with the kinetic friction mu_k F_n; on ellipsoids it rests on their lowest points. Planes in
// the vehicle frame of a prescribed root: a vehicle at constant velocity is indistinguishable
// from one at rest, and a uniformly braking one from one at rest with gravity minus its
// acceleration (the equivalence of the two is exact for a translating frame).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "allmin/contact/contact.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/root_motion.hpp"
#include "allmin/simulation/simulation.hpp"
#include "test_environment.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

using test::environment;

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
  Simulation sim(model, environment(s, floor_contacts(law)));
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
  Simulation sim(model, environment(s, floor_contacts(law)));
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

TEST(Contact, EllipsoidsRestOnTheirLowestPoints) {
  ContactLaw law;
  law.dissipation = 3;
  const Model model = block_model(0);
  ContactModel contacts = floor_contacts(law);
  // Each corner an ellipsoid, its axes rotated in the body (roll 0.5, pitch -0.3 rad) and
  // mirrored with the corner (S Q S, S = diag(sign x, sign y, 1)), so that the lowest points,
  // off-centre below each ellipsoid, still form a rectangle centred under the COM: equal loads.
  const Vec3 radii(0.02, 0.008, 0.012);
  const Mat3 Q = (Eigen::AngleAxisd(-0.3, Vec3::UnitY()) * Eigen::AngleAxisd(0.5, Vec3::UnitX()))
                     .toRotationMatrix();
  for (ContactSphere& e : contacts.spheres) {
    const Mat3 S = Vec3(e.center.x() > 0 ? 1 : -1, e.center.y() > 0 ? 1 : -1, 1).asDiagonal();
    e.radius = 0;
    e.radii = radii;
    e.rotation = S * Q * S;
  }
  // The ellipsoid's depth below its centre, min over its surface of z, by brute force over
  // a fine grid of directions (spacing 1e-3 rad: error ~ 0.02 m x 1e-6 / 2).
  double depth_below_center = 0;
  for (int i = 0; i <= 3142; ++i) {
    for (int j = 0; j < 6284; ++j) {
      const double th = i * 1e-3, ph = j * 1e-3;
      const Vec3 u(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      depth_below_center = std::max(depth_below_center, -(Q * radii.cwiseProduct(u)).z());
    }
  }
  IntegratorSettings s;
  s.rtol = s.atol = 1e-9;
  Simulation sim(model, environment(s, contacts));
  VecX q = VecX::Zero(model.nq);
  q[2] = kHalfHeight + depth_below_center;  // just touching
  q[3] = 1;
  sim.reset(0, sim.rest_state(q, 0.0));
  sim.advance_to(2.0);
  const double expected = weight_penetration(law, kG);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(sim.contact_data().penetration[i], expected, 1e-8);
    EXPECT_NEAR(sim.contact_data().point[i].z(), -expected, 1e-8);
  }
  EXPECT_NEAR(sim.state()[2], kHalfHeight + depth_below_center - expected, 1e-7);
}

// A 1.2 m leg hinged (about y) to a vehicle whose motion is prescribed; its tip sphere leans
// on the floor at 0.6 rad from the vertical, held there by friction.
constexpr double kLeg = 1.2, kTip = 0.02, kLean = 0.6;

Model leg_model(const Vec3& gravity) {
  std::ostringstream y;
  y.precision(17);
  y << "format: allmin-model/1\nname: leg\n"
       "units: {length: m, mass: kg, time: s, force: N, angle: rad}\n"
    << "gravity: [" << gravity.x() << ", " << gravity.y() << ", " << gravity.z() << "]\n"
    << "root: {body: cart, mode: prescribed, position: [0, 0, 1]}\n"
       "limit_laws:\n  range_of_motion: {k: 100, d: 0.001, thresholds: range}\n"
       "bodies:\n"
       "  - name: cart\n    mass: 10\n"
       "    geometry: {type: elliptic_cylinder, r_x: 0.1, r_y: 0.1, h_z: 0.1}\n"
       "    com: [0, 0, 0]\n"
       "  - name: leg\n    mass: 3\n"
       "    geometry: {type: elliptic_cylinder, r_x: 0.02, r_y: 0.02, h_z: "
    << kLeg << "}\n    d1: " << kLeg / 2 << "\n    d2: " << kLeg / 2
    << "\njoints:\n  - name: hinge\n    type: revolute\n    parent: cart\n    child: leg\n"
       "    location: [0, 0, 0]\n    dofs:\n      - {name: swing, axis: [0, 1, 0], range: [-3, "
       "3]}\n";
  return load_model(test::write_temp("leg.yaml", y.str()));
}

// The swing angle over 0.4 s (every 10 ms) with the floor in `frame` and the vehicle moving
// at initial velocity v0 with constant acceleration a.
std::vector<double> leg_swing(const Model& model, PlaneFrame frame, const Vec3& v0, const Vec3& a) {
  ContactModel c;
  const double floor_z = 1 - kLeg * std::cos(kLean) - kTip + 0.001;  // the tip 1 mm in
  c.planes.push_back({"floor", Vec3(0, 0, floor_z), Vec3::UnitZ(), frame});
  c.spheres.push_back({"tip", 1, Vec3(0, 0, -kLeg), kTip});
  ContactLaw law;
  law.dissipation = 2;
  c.pairs.push_back({0, 0, law});
  VehicleMotion::Profile profile;
  profile.linear_acceleration = {a};
  profile.initial_velocity = v0;
  IntegratorSettings s;
  s.rtol = 1e-10;
  s.atol = 1e-12;
  Environment e = environment(s, c);
  e.root_motion.emplace(profile, model.root_rotation, model.root_position);
  Simulation sim(model, std::move(e));
  VecX q(1);
  q << kLean;
  sim.reset(0, sim.rest_state(q, 0.0));
  std::vector<double> swing;
  for (int k = 1; k <= 40; ++k) swing.push_back(sim.advance_to(0.01 * k)[0]);
  return swing;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double out = 0;
  for (size_t i = 0; i < a.size(); ++i) out = std::max(out, std::fabs(a[i] - b[i]));
  return out;
}

TEST(Contact, VehiclePlanesMoveWithTheVehicle) {
  const Model model = leg_model(Vec3(0, 0, -kG));
  const std::vector<double> at_rest =
      leg_swing(model, PlaneFrame::world, Vec3::Zero(), Vec3::Zero());
  // The leg moves: it slides down (tip friction at its limit) or settles, not a no-op.
  EXPECT_GT(std::fabs(at_rest.back() - kLean), 1e-4);
  // 5 m/s forward with the floor in the vehicle: the same motion (integrator error only,
  // rtol 1e-10 over 0.4 s: well below 1e-7 rad).
  const std::vector<double> cruising =
      leg_swing(model, PlaneFrame::vehicle, Vec3(5, 0, 0), Vec3::Zero());
  EXPECT_LT(max_difference(cruising, at_rest), 1e-7);
  // Control: the same cruise over a world floor drags the tip over the ground (a difference
  // of 1e3 x the tolerance above shows that the test can tell the frames apart).
  const std::vector<double> dragged =
      leg_swing(model, PlaneFrame::world, Vec3(5, 0, 0), Vec3::Zero());
  EXPECT_GT(max_difference(dragged, at_rest), 1e-4);
}

TEST(Contact, BrakingVehicleEqualsTiltedGravity) {
  const Vec3 braking(-3, 0, 0);
  const std::vector<double> braked =
      leg_swing(leg_model(Vec3(0, 0, -kG)), PlaneFrame::vehicle, Vec3(10, 0, 0), braking);
  // At rest, with the inertial acceleration -a added to gravity.
  const std::vector<double> tilted = leg_swing(leg_model(Vec3(0, 0, -kG) - braking),
                                               PlaneFrame::world, Vec3::Zero(), Vec3::Zero());
  EXPECT_LT(max_difference(braked, tilted), 1e-7);
  const std::vector<double> unbraked =
      leg_swing(leg_model(Vec3(0, 0, -kG)), PlaneFrame::vehicle, Vec3(10, 0, 0), Vec3::Zero());
  EXPECT_GT(max_difference(braked, unbraked), 1e-3);  // braking matters
}

// Stick-slip with hysteresis: the block pushed along the floor at v0 slides (its spring-damper
// force d_t v0 = 100 N per sphere is far beyond mu_s F_n = 4.4 N), decelerates at mu_k g and
// sticks again as it stops. Each sphere switches exactly once (slide to stick, located where
// |f| falls through mu_k F_n); while sliding each carries exactly mu_k F_n, once stuck at most
// mu_s F_n. A law without memory would instead flip back and forth near the stop, where
// d_t |v| < (mu_s - mu_k) F_n.
TEST(Contact, SlidingBlockSticksOnceAsItStops) {
  ContactLaw law;  // mu_s 0.9, mu_k 0.8, k_t 2e4 N/m, d_t 200 N s/m
  law.dissipation = 3;
  const Model model = block_model(0);
  IntegratorSettings s;
  s.rtol = 1e-8;
  s.atol = 1e-10;
  Simulation sim(model, environment(s, floor_contacts(law)));
  VecX y0 = resting_state(sim, weight_penetration(law, kG));
  const double v0 = 0.5;
  y0[model.nq] = v0;  // the root's linear velocity along x (root frame = world at identity)
  sim.reset(0, y0);
  std::vector<int> switches(4, 0);
  std::vector<char> mode = sim.contact_data().sliding;
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(mode[i]) << "pair " << i;
  std::vector<double> stuck_at(4, -1);  // the first output at which each pair sticks
  long sliding_rows = 0;
  const double x0 = y0[0];
  for (int k = 1; k <= 3000; ++k) {
    sim.advance_to(1e-4 * k);
    const ContactData& c = sim.contact_data();
    for (size_t i = 0; i < 4; ++i) {
      if (c.sliding[i] != mode[i]) ++switches[i], mode[i] = c.sliding[i];
      if (!c.sliding[i] && stuck_at[i] < 0) stuck_at[i] = sim.time();
      const double tangential = (c.force[i] - c.normal_force[i] * Vec3::UnitZ()).norm();
      if (c.sliding[i]) {
        ++sliding_rows;
        EXPECT_NEAR(tangential, law.mu_kinetic * c.normal_force[i], 1e-9 * c.normal_force[i]);
      } else {
        EXPECT_LE(tangential, law.mu_static * c.normal_force[i] * (1 + 1e-9));
      }
    }
  }
  // Located switches, each restarting the integrator: at most one per pair (pairs that stop
  // at the same instant share one).
  EXPECT_GE(sim.stats().events, 1);
  EXPECT_LE(sim.stats().events, 4);
  const double t_stop = v0 / (law.mu_kinetic * kG);  // 63.7 ms
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(switches[i], 1) << "pair " << i;
    EXPECT_FALSE(sim.contact_data().sliding[i]) << "pair " << i;
    // The slide decelerates at mu_k g (friction exactly mu_k F_n, the normal forces summing to
    // m g): it ends at t_stop, seen on the 0.1 ms output grid. The heave and pitch the friction
    // torque excites shift the normal-force sum while they last (c = 3 s/m damps them within
    // ~10 ms): 0.5 ms allows for that, and is 1/8 of what a 6 % error in mu_k g would shift.
    EXPECT_NEAR(stuck_at[i], t_stop, 5e-4) << "pair " << i;
  }
  EXPECT_GT(sliding_rows, 4 * 600);
  const double distance = v0 * v0 / (2 * law.mu_kinetic * kG);
  const double s_k = law.mu_kinetic * kMass * kG / 4 / law.tangential_stiffness;
  // At rest: the slide's distance v0^2 / (2 mu_k g) = 15.9 mm, less the stretch s_k = mu_k F_n /
  // k_t = 0.2 mm the springs hold at the stop and give back as they relax (critically damped:
  // 4 d_t = 2 sqrt(4 k_t m)), the pitch coupling adding a fraction of it.
  const double dx = sim.state()[0] - x0;
  EXPECT_GT(dx, distance - 2 * s_k);
  EXPECT_LT(dx, distance - 0.5 * s_k);
}

// The one check of the contact rules names the entry and field, in the message and as fields
// (for readers that point at a file's line); the Simulation runs it on its environment.
TEST(Contact, RulesAreCheckedOnceWithTheEntryNamed) {
  const Model model = block_model(0);
  ContactLaw law;
  ContactModel bad = floor_contacts(law);
  bad.spheres[2].radius = -0.01;
  try {
    validate_contacts(model, bad);
    ADD_FAILURE() << "no ContactError";
  } catch (const ContactError& e) {
    EXPECT_EQ(e.list(), "spheres");
    EXPECT_EQ(e.index(), 2u);
    EXPECT_EQ(e.field(), "radius");
    EXPECT_EQ(e.rule(), "must be positive, got -0.01");
    EXPECT_STREQ(e.what(), "spheres[2].radius: must be positive, got -0.01");
  }
  law.mu_kinetic = 1.0;  // above mu_static 0.9
  EXPECT_THROW(Simulation(model, environment({}, floor_contacts(law))), ContactError);
  ContactModel vehicle = floor_contacts(ContactLaw{});
  vehicle.planes[0].frame = PlaneFrame::vehicle;  // the block's root is free, not prescribed
  try {
    validate_contacts(model, vehicle);
    ADD_FAILURE() << "no ContactError";
  } catch (const ContactError& e) {
    EXPECT_EQ(std::string(e.list()) + "." + e.field(), "planes.frame");
  }
  ContactModel good = floor_contacts(ContactLaw{});
  good.planes[0].normal = Vec3(0, 0, 2);
  validate_contacts(model, good);
  EXPECT_EQ(good.planes[0].normal, Vec3::UnitZ());
}

}  // namespace
}  // namespace allmin
