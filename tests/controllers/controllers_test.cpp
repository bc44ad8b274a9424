// Muscle-level controllers in the simulation (bundled model, pelvis fixed, gravity on): the
// delay buffer against the undelayed law, posture holding by lambda control, the reflex
// trigger, and a user controller through the C++ interface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "allmin/controllers/lambda_controller.hpp"
#include "allmin/controllers/reflex_controller.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/simulation/simulation.hpp"

namespace allmin {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

const Model& bundled() {
  static const Model model = load_model(bundled_model_path());
  return model;
}

// The neutral posture with the right elbow flexed by `elbow_deg` (flexion is negative).
VecX elbow_posture(const Model& model, double elbow_deg) {
  VecX q = VecX::Zero(model.nq);
  if (model.root_nv() > 0) q[3] = 1;
  q[model.nq - model.nv + model.dof_id("elbow_r_flex_ext")] = elbow_deg * kDegree;
  return q;
}

// The state, the stimulation the muscles received and dl_CE at every output time.
struct Record {
  std::vector<double> t;
  std::vector<VecX> y, u, dlce;
};

Record run(Simulation& sim, const VecX& y0, double duration, double dt) {
  sim.excitation().setConstant(0.01);
  sim.reset(0, y0);
  Record r;
  const auto keep = [&] {
    r.t.push_back(sim.time());
    r.y.push_back(sim.state());
    r.u.push_back(sim.data().muscle_excitation);
    r.dlce.push_back(sim.data().muscle_dlce);
  };
  keep();
  const long n = std::lround(duration / dt);
  for (long k = 1; k <= n; ++k) {
    sim.advance_to(static_cast<double>(k) * dt);
    keep();
  }
  return r;
}

std::vector<int> ids(const Model& model, std::initializer_list<const char*> names) {
  std::vector<int> out;
  for (const char* n : names) out.push_back(model.muscle_id(n));
  return out;
}

// The elbow flexors and extensors under lambda control with a 20 ms delay, forearm released
// horizontal so that it falls and the controller works. At every output time t >= delay the
// recorded u is compared with the law applied to the recorded l_CE and dl_CE at t - delay (the
// delay is 20 output intervals). Both sides interpolate the same accepted solution: the
// controller by cubic Hermite of the accepted steps (l_CE and f's dl_CE there), the
// record by CVODE's own polynomial and f(t, y(t)) at the interpolated state.
// - kd = 0: only l_CE enters, and the two interpolants differ by about the local error the
//   tolerances allow, rtol |l_CE| + atol; the bound is twice kp / l_CEopt times that (1.1 x the
//   single bound was measured at 1e-6 on the calibrated model, 0.33 x at 1e-8).
// - kd = 1 s: dl_CE of a stiff muscle amplifies state differences (f at an interpolated state
//   against the interpolant's derivative), so no a-priori bound is sharp; the test asserts that
//   the difference falls at least 10x when the tolerances fall 100x (a wrong shift or a trial
//   evaluation in the history would not converge). Measured: 1.2e-2 (1e-6), 2.3e-4 (1e-8).
TEST(Controllers, DelayedLambdaCommandEqualsTheLawOnTheDelayedRecord) {
  const Model& model = bundled();
  const double delay = 0.02, dt = 1e-3;
  const std::vector<int> muscles = ids(model, {"EF_r", "EE_r"});
  const auto worst_error = [&](double tol, double kd, double* bound,
                               IntegratorKind kind = IntegratorKind::cvode_bdf) {
    IntegratorSettings s;
    s.kind = kind;
    s.rtol = s.atol = tol;
    Environment environment;
    environment.integrator = s;
    Simulation sim(model, environment);
    LambdaParameters gains;
    gains.kd = kd;
    auto controller = std::make_shared<LambdaController>(
        muscles, std::vector<LambdaParameters>{gains}, delay, false);
    sim.add_controller(controller);
    const Record r = run(sim, sim.rest_state(elbow_posture(model, -90), 0.01), 0.4, dt);
    const int lag = static_cast<int>(std::lround(delay / dt));
    const StateLayout& layout = sim.layout();
    double worst = 0, largest_u = 0;
    *bound = 0;
    for (size_t k = lag; k < r.t.size(); ++k) {
      for (size_t i = 0; i < muscles.size(); ++i) {
        const int m = muscles[i];
        const double l_CEopt = model.muscle_params[m].l_CEopt, lce = r.y[k - lag][layout.lce + m];
        const double expected = lambda_command(controller->parameters()[i], l_CEopt, lce,
                                               r.dlce[k - lag][m], 0.01, false);
        worst = std::max(worst, std::abs(r.u[k][m] - expected));
        largest_u = std::max(largest_u, r.u[k][m]);
        // CVODE accepts a step when its *estimated* local error is within the tolerance; the
        // true error of the interpolant can exceed the estimate by a small factor: 2.
        *bound = std::max(*bound, 2 * gains.kp / l_CEopt * (tol * lce + tol));
      }
    }
    // Before the delay has passed, the history is the initial state: u = law(initial) = 0.
    for (size_t k = 0; k < static_cast<size_t>(lag); ++k)
      for (const int m : muscles) EXPECT_EQ(r.u[k][m], 0.0) << r.t[k];
    EXPECT_GT(largest_u, 0.05);  // the controller acted (the comparison is not 0 = 0)
    return worst;
  };
  double bound = 0, unused = 0;
  for (const double tol : {1e-6, 1e-8}) {
    const double error = worst_error(tol, 0, &bound);
    std::printf("kd = 0, tol %.0e: delayed u vs law on the delayed record %.2e (bound %.2e)\n", tol,
                error, bound);
    EXPECT_LE(error, bound);
  }
  // The explicit integrator's history (Dormand-Prince dense output): its interpolant is not
  // bounded by the local error test, so it is held to convergence instead (as kd = 1 s below).
  const double explicit_coarse = worst_error(1e-6, 0, &unused, IntegratorKind::arkode_erk);
  const double explicit_fine = worst_error(1e-8, 0, &unused, IntegratorKind::arkode_erk);
  std::printf("kd = 0, arkode_erk: %.2e (tol 1e-6), %.2e (tol 1e-8)\n", explicit_coarse,
              explicit_fine);
  EXPECT_LE(explicit_fine, explicit_coarse / 10);
  const double coarse = worst_error(1e-6, 1, &unused), fine = worst_error(1e-8, 1, &unused);
  std::printf("kd = 1 s: %.2e (tol 1e-6), %.2e (tol 1e-8)\n", coarse, fine);
  EXPECT_LE(fine, coarse / 10);
}

// A controller through the C++ interface that drives EE_r from EF_r's signals. With muscle
// forces off the skeleton, EF_r (fully stimulated, open loop) follows the same trajectory
// whatever EE_r receives, so the delayed run's command must be the undelayed run's shifted
// by the delay. The two runs are separate integrations (different steps: the delay limits the
// step), so they differ by their global errors, a small multiple of the tolerance in l_CE;
// the command's gain is 10 / l_CEopt on l_CE and 0.1 s / l_CEopt on dl_CE, and at
// rtol = atol = 1e-8 the bound 1e-4 allows a few 1e-7 m in l_CE and a few 1e-5 m/s in dl_CE.
class FollowController : public Controller {
 public:
  FollowController(int source, int target, double delay)
      : Controller({target}, delay), source_(source) {}
  std::string kind() const override { return "follow"; }
  void start(const Model&, const ControllerInput& in, bool first) override {
    if (first) reference_ = in.lce[source_];
  }
  void command(const Model& model, const ControllerInput& in, Eigen::VectorXd& u) override {
    const double l_CEopt = model.muscle_params[source_].l_CEopt;
    u[muscles()[0]] = std::clamp(
        0.5 + (10 * (in.lce[source_] - reference_) + 0.1 * in.dlce[source_]) / l_CEopt, 0.0, 1.0);
  }

 private:
  int source_;
  double reference_ = 0;
};

TEST(Controllers, DelayedOutputIsTheUndelayedOutputShiftedByTheDelay) {
  const Model& model = bundled();
  const int EF_r = model.muscle_id("EF_r"), EE_r = model.muscle_id("EE_r");
  const double delay = 0.025, dt = 1e-3;
  const auto record = [&](double d) {
    IntegratorSettings s;
    s.rtol = s.atol = 1e-8;
    Environment environment;
    environment.muscles = false;
    environment.integrator = s;
    Simulation sim(model, environment);
    sim.add_controller(std::make_shared<FollowController>(EF_r, EE_r, d));
    sim.set_stimulation_schedule([&](double, VecX& u) {
      u.setConstant(0.01);
      u[EF_r] = 1;
    });
    return run(sim, sim.rest_state(elbow_posture(model, -30), 0.01), 0.3, dt);
  };
  const Record undelayed = record(0), delayed = record(delay);
  const int lag = static_cast<int>(std::lround(delay / dt));
  double worst = 0, range = 0;
  for (size_t k = lag; k < delayed.t.size(); ++k) {
    worst = std::max(worst, std::abs(delayed.u[k][EE_r] - undelayed.u[k - lag][EE_r]));
    range = std::max(range, std::abs(undelayed.u[k - lag][EE_r] - 0.5));
  }
  std::printf("delayed vs shifted undelayed: %.2e (command range %.3f)\n", worst, range);
  EXPECT_GT(range, 0.05);  // the command moved
  EXPECT_LT(range, 0.5);   // and never saturated (the comparison sees the law, not a clamp)
  EXPECT_LE(worst, 1e-4);
}

// The forearm released horizontal (elbow -90 deg): passive (every muscle at u = 0.01) it falls
// towards hanging; under lambda control of the elbow muscles (kp = 3, kd = 1 s, lambda = the
// initial l_CE; no delay, and 10 ms delay) it stays within 20 deg of it (measured 13 and 14 deg;
// at 25 ms this kd makes the loop ring, 47 deg). The bound is a behaviour, a sixth of the
// passive drift (113 deg), not an analytic limit.
TEST(Controllers, LambdaControlHoldsTheForearmThatFallsWithoutIt) {
  const Model& model = bundled();
  const int elbow = model.nq - model.nv + model.dof_id("elbow_r_flex_ext");
  const auto drift = [&](int variant) {
    Simulation sim(model);
    if (variant > 0) {
      sim.add_controller(std::make_shared<LambdaController>(
          ids(model, {"EF_r", "EE_r"}), std::vector<LambdaParameters>{LambdaParameters{}},
          variant == 2 ? 0.01 : 0.0, false));
    }
    const Record r = run(sim, sim.rest_state(elbow_posture(model, -90), 0.01), 1.0, 0.01);
    double worst = 0;
    for (const VecX& y : r.y) worst = std::max(worst, std::abs(y[elbow] + 90 * kDegree));
    return worst / kDegree;
  };
  const double passive = drift(0), held = drift(1), held_delayed = drift(2);
  std::printf("elbow drift over 1 s: passive %.1f deg, lambda %.1f deg, lambda + 10 ms %.1f deg\n",
              passive, held, held_delayed);
  EXPECT_GT(passive, 45);
  EXPECT_LT(held, 20);
  EXPECT_LT(held_delayed, 20);
}

// The reflex on EF_r (threshold 0.05, delay 25 ms) as the released forearm falls and stretches
// it: u stays at the open-loop 0.01 until the delayed strain exceeds the threshold, then is 1.
// From the record: t_c, the first output time whose strain exceeds the threshold; the first
// output time with u = 1 is within one output interval of t_c + delay (the crossing lies in
// the interval before t_c), and no earlier one has it.
TEST(Controllers, ReflexTriggersWhenTheDelayedStrainCrossesTheThreshold) {
  const Model& model = bundled();
  const int EF_r = model.muscle_id("EF_r");
  const double delay = 0.025, threshold = 0.05, dt = 1e-3;
  Simulation sim(model);
  auto reflex = std::make_shared<ReflexController>(
      std::vector<int>{EF_r}, std::vector<ReflexParameters>{{threshold, NAN}}, delay);
  sim.add_controller(reflex);
  const Record r = run(sim, sim.rest_state(elbow_posture(model, -90), 0.01), 0.5, dt);
  const double reference = reflex->parameters()[0].reference;
  const int lce = sim.layout().lce + EF_r;
  EXPECT_EQ(reference, r.y[0][lce]);  // the default reference: the initial l_CE
  size_t crossing = 0, fired = 0;
  for (size_t k = 0; k < r.t.size() && !crossing; ++k)
    if ((r.y[k][lce] - reference) / reference > threshold) crossing = k;
  for (size_t k = 0; k < r.t.size() && !fired; ++k)
    if (r.u[k][EF_r] == 1.0) fired = k;
  ASSERT_GT(crossing, 0u) << "the strain never crossed the threshold";
  ASSERT_GT(fired, 0u) << "the reflex never fired";
  std::printf("strain crossed %.3f at t = %.3f s; u = 1 from t = %.3f s\n", threshold,
              r.t[crossing], r.t[fired]);
  for (size_t k = 0; k < fired; ++k) EXPECT_EQ(r.u[k][EF_r], 0.01) << r.t[k];
  EXPECT_NEAR(r.t[fired], r.t[crossing] + delay, dt + 1e-9);
  // After that, u follows the latch run over the recorded delayed strain: on above the
  // threshold, held while >= 0, off below 0 until the threshold again. Samples within 1e-3 of
  // 0 or of the threshold could go either way between output times (the latch sees the
  // accepted steps): there the expectation takes the observed state and goes on.
  const int lag = static_cast<int>(std::lround(delay / dt));
  bool on = true;
  int checked_on = 0, checked_off = 0, held_below_threshold = 0;
  for (size_t k = fired; k < r.t.size(); ++k) {
    const double strain = (r.y[k - lag][lce] - reference) / reference;
    const bool observed = r.u[k][EF_r] == 1.0;
    if (std::abs(strain) < 1e-3 || std::abs(strain - threshold) < 1e-3) {
      on = observed;
      continue;
    }
    on = strain > threshold || (on && strain >= 0);
    EXPECT_EQ(observed, on) << r.t[k] << " strain " << strain;
    (on ? checked_on : checked_off) += 1;
    if (on && strain < threshold) ++held_below_threshold;
    if (!observed) {
      EXPECT_EQ(r.u[k][EF_r], 0.01) << r.t[k];
    }
  }
  std::printf("after firing: %d samples on (%d below the threshold, held), %d off\n", checked_on,
              held_below_threshold, checked_off);
  EXPECT_GT(held_below_threshold, 0);  // the hold was exercised
  EXPECT_GT(checked_off, 0);           // and the release
}

TEST(Controllers, BadControllersAreRejected) {
  const Model& model = bundled();
  Simulation sim(model);
  const std::vector<LambdaParameters> one{LambdaParameters{}};
  EXPECT_THROW(LambdaController({0}, one, -0.01, false), std::invalid_argument);
  EXPECT_THROW(LambdaController({0, 1}, {LambdaParameters{}, LambdaParameters{}, {}}, 0, false),
               std::invalid_argument);
  sim.add_controller(std::make_shared<LambdaController>(std::vector<int>{0}, one, 0, false));
  EXPECT_THROW(
      sim.add_controller(std::make_shared<LambdaController>(std::vector<int>{0}, one, 0, false)),
      std::invalid_argument);
  EXPECT_THROW(
      sim.add_controller(std::make_shared<LambdaController>(std::vector<int>{999}, one, 0, false)),
      std::invalid_argument);
  IntegratorSettings fixed;
  fixed.kind = IntegratorKind::fixed_step;
  fixed.fixed_step = 1e-3;
  Environment fixed_environment;
  fixed_environment.integrator = fixed;
  Simulation fixed_sim(model, fixed_environment);
  EXPECT_THROW(fixed_sim.add_controller(
                   std::make_shared<LambdaController>(std::vector<int>{0}, one, 5e-4, false)),
               std::invalid_argument);
}

}  // namespace
}  // namespace allmin
