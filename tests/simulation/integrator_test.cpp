// SUNDIALS integrators through allmin's wrapper: accuracy against closed forms, failure
// reporting, and on the bundled model the static equilibrium and the agreement of the
// implicit and explicit integrators.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/equilibrium.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "allmin/simulation/integrator.hpp"
#include "allmin/simulation/rest_state.hpp"
#include "allmin/simulation/rhs.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

// y' = A y for a lightly damped oscillator and a fast decay, y(t) known in closed form.
void oscillator(double, const double* y, double* ydot) {
  ydot[0] = y[1];
  ydot[1] = -100 * y[0] - 0.2 * y[1];
  ydot[2] = -50 * y[2];
}

Eigen::Vector3d oscillator_exact(double t) {
  // x'' + 0.2 x' + 100 x = 0, x(0) = 1, x'(0) = 0: x = e^{-0.1 t} (cos wd t + 0.1/wd sin wd t)
  // with wd = sqrt(100 - 0.01).
  const double wd = std::sqrt(100 - 0.01);
  const double decay = std::exp(-0.1 * t);
  const double x = decay * (std::cos(wd * t) + 0.1 / wd * std::sin(wd * t));
  const double v = -decay * (100 / wd) * std::sin(wd * t);
  return {x, v, std::exp(-50 * t)};
}

double oscillator_error(IntegratorSettings settings) {
  Integrator integrator(3, oscillator, settings);
  integrator.reset(0, Eigen::Vector3d(1, 0, 1));
  Eigen::VectorXd y(3);
  double worst = 0;
  for (int k = 1; k <= 20; ++k) {  // dense output at 0.1 s, 20 output times
    integrator.advance_to(0.1 * k, y);
    worst = std::max(worst, (y - oscillator_exact(0.1 * k)).cwiseAbs().maxCoeff());
  }
  return worst;
}

// y' = -y, y' = -50 y and y' = cos t from y = (1, 1, 0) on [0, 2]: contractive or
// quadrature-like components, so local errors do not accumulate beyond a small multiple of the
// requested tolerance (each is damped by e^(-lambda t) or summed over a bounded integrand); 100 x
// tolerance bounds it, and the error must fall as the tolerance falls.
void decay(double t, const double* y, double* ydot) {
  ydot[0] = -y[0];
  ydot[1] = -50 * y[1];
  ydot[2] = std::cos(t);
}

double decay_error(const IntegratorSettings& settings) {
  Integrator integrator(3, decay, settings);
  integrator.reset(0, Eigen::Vector3d(1, 1, 0));
  Eigen::VectorXd y(3);
  double worst = 0;
  for (int k = 1; k <= 20; ++k) {  // dense output every 0.1 s
    const double t = 0.1 * k;
    integrator.advance_to(t, y);
    const Eigen::Vector3d exact(std::exp(-t), std::exp(-50 * t), std::sin(t));
    worst = std::max(worst, (y - exact).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(Integrator, ConvergesAsToleranceShrinks) {
  for (IntegratorKind kind : {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk}) {
    double previous = 1;
    for (double tol : {1e-4, 1e-6, 1e-8}) {
      IntegratorSettings s;
      s.kind = kind;
      s.rtol = tol;
      s.atol = tol;
      const double error = decay_error(s);
      EXPECT_LT(error, 100 * tol) << to_string(kind) << " " << tol;
      EXPECT_LT(error, previous) << to_string(kind) << " " << tol;
      previous = error;
    }
  }
}

// The fixed-step method on the lightly damped oscillator: halving the step divides the error by
// 2^4 (order 4), within half an order.
TEST(Integrator, FixedStepHasOrderFour) {
  IntegratorSettings fixed;
  fixed.kind = IntegratorKind::fixed_step;
  fixed.fixed_step = 2e-3;
  const double coarse = oscillator_error(fixed);
  fixed.fixed_step = 1e-3;
  const double fine = oscillator_error(fixed);
  EXPECT_NEAR(std::log2(coarse / fine), 4.0, 0.5);
}

TEST(Integrator, NonFiniteDerivativeStopsWithTimeAndState) {
  const auto rhs = [](double t, const double* y, double* ydot) {
    ydot[0] = 1;
    ydot[1] = t > 0.5 ? std::log(-1.0) * y[1] : 0.0;
  };
  for (IntegratorKind kind : {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk}) {
    IntegratorSettings s;
    s.kind = kind;
    s.max_step = 0.01;  // so that the first evaluation past t = 0.5 is before 0.52
    Integrator integrator(2, rhs, s, [](int i) { return i == 1 ? "q/knee" : "other"; });
    integrator.reset(0, Eigen::Vector2d(0, 1));
    Eigen::VectorXd y(2);
    try {
      integrator.advance_to(1.0, y);
      FAIL() << "no error";
    } catch (const IntegrationError& e) {
      EXPECT_NE(std::string(e.what()).find("'q/knee'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("nan"), std::string::npos) << e.what();
      EXPECT_GT(e.time(), 0.5);
      EXPECT_LT(e.time(), 0.52);
      EXPECT_NE(std::string(e.what()).find("at t = 0.5"), std::string::npos) << e.what();
    }
  }
}

// The bundled model, gravity off, muscles at rest in static equilibrium (gamma = u constant,
// l_CE from equilibrium_lce_for_calcium), muscles not acting on the skeleton (their forces
// are not balanced across joints): every state stays put. Allowed drift 1e-6 (the issue's
// bound), against a tolerance of 1e-10.
TEST(Integrator, StaticEquilibriumStaysPut) {
  const std::string text = test::replace_once(test::read_text(bundled_model_path()),
                                              "gravity: [0, 0, -9.81]", "gravity: [0, 0, 0]");
  const Model model = load_model(test::write_temp("no_gravity.yaml", text));
  const StateLayout layout(model);
  Data data(model);
  const double gamma = 0.2;
  std::vector<EquilibriumStatus> statuses;
  const VecX y0 = rest_state(model, data, VecX::Zero(model.nq), gamma, &statuses);
  for (int m = 0; m < model.nmuscle(); ++m) {
    ASSERT_EQ(statuses[m], EquilibriumStatus::ok) << model.muscle_names[m];
    data.muscle_excitation[m] = gamma;
  }
  Environment environment;
  environment.muscles = false;
  Workspace workspace(model, environment);
  IntegratorSettings s;
  s.rtol = s.atol = 1e-10;
  Integrator integrator(
      layout.size,
      [&](double t, const double* y, double* ydot) {
        evaluate_rhs(model, environment, data, workspace, t, y, ydot);
      },
      s, [&](int i) { return state_name(model, i); });
  integrator.reset(0, y0);
  VecX y(layout.size);
  integrator.advance_to(1.0, y);
  EXPECT_LE((y - y0).cwiseAbs().maxCoeff(), 1e-6);
}

// "arm-flexion": EF_r fully stimulated from rest, gravity on, every other muscle at a low
// stimulation, 0.12 s (the elbow flexes about 100 deg, short of its flexion stop). CVODE at
// rtol = atol = 1e-7 / 1e-9 and ARKODE's explicit Dormand-Prince at 1e-8 against CVODE at 1e-11:
// the error falls with the tolerance, and every run stays within 1e3 x its tolerance of the
// reference. That bound is loose on purpose (a global error of a stiff nonlinear system has no
// sharp a-priori bound); the measured errors are printed (about 320x, 37x and 4x the tolerance
// on the calibrated model). At 1e-6 this faster flexion leaves CVODE's error outside that
// regime (8e-4 rad, 840x, against 1.4e-7 at 1e-8), so the pair starts at 1e-7.
TEST(Integrator, ArmFlexionImplicitAndExplicitAgree) {
  const Model model = load_model(bundled_model_path());
  const StateLayout layout(model);
  Data setup(model);
  const VecX y0 = rest_state(model, setup, VecX::Zero(model.nq), 0.01);
  const int EF_r = model.muscle_id("EF_r"), elbow = model.dof_id("elbow_r_flex_ext");
  const Environment environment;
  const auto run = [&](IntegratorKind kind, double tol) {
    Data data(model);
    Workspace workspace(model, environment);
    for (int m = 0; m < model.nmuscle(); ++m) data.muscle_excitation[m] = m == EF_r ? 1.0 : 0.01;
    IntegratorSettings s;
    s.kind = kind;
    s.rtol = tol;
    s.atol = tol;
    Integrator integrator(
        layout.size,
        [&](double t, const double* y, double* ydot) {
          evaluate_rhs(model, environment, data, workspace, t, y, ydot);
        },
        s, [&](int i) { return state_name(model, i); });
    integrator.reset(0, y0);
    VecX y(layout.size);
    std::vector<VecX> q;
    for (int k = 1; k <= 12; ++k) {
      integrator.advance_to(0.01 * k, y);
      q.push_back(y.head(model.nq));
    }
    return q;
  };
  const auto reference = run(IntegratorKind::cvode_bdf, 1e-11);
  const auto max_error = [&](const std::vector<VecX>& q) {
    double e = 0;
    for (size_t k = 0; k < q.size(); ++k)
      e = std::max(e, (q[k] - reference[k]).cwiseAbs().maxCoeff());
    return e;
  };
  EXPECT_LT(reference.back()[elbow], -0.1);  // the elbow flexed (flexion is negative)
  const double cvode7 = max_error(run(IntegratorKind::cvode_bdf, 1e-7));
  const double cvode9 = max_error(run(IntegratorKind::cvode_bdf, 1e-9));
  const double erk8 = max_error(run(IntegratorKind::arkode_erk, 1e-8));
  EXPECT_LT(cvode9, cvode7);
  EXPECT_LT(cvode7, 1e3 * 1e-7);
  EXPECT_LT(cvode9, 1e3 * 1e-9);
  EXPECT_LT(erk8, 1e3 * 1e-8);
  RecordProperty("max_q_error_cvode_1e-7", std::to_string(cvode7));
  RecordProperty("max_q_error_cvode_1e-9", std::to_string(cvode9));
  RecordProperty("max_q_error_erk_1e-8", std::to_string(erk8));
  std::printf("max |q - q_ref| [rad]: cvode 1e-7 %.3g, cvode 1e-9 %.3g, erk 1e-8 %.3g\n", cvode7,
              cvode9, erk8);
}

// A stop time: y' = 1 + max(0, t - 0.3) has a kink at t = 0.3 (y = t + (t - 0.3)^2 / 2).
// With 0.3 as the stop time no right-hand side is evaluated past it before the integrator
// lands on it, and the integration then continues from there: a later call without a stop
// time must not return the stop time's state (SUNDIALS keeps a stop time reached exactly at
// an output and returns there first), with or without the per-step hook.
TEST(Integrator, StopTimeIsNeverPassedAndIntegrationGoesOn) {
  for (const IntegratorKind kind : {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk}) {
    for (const bool hook : {false, true}) {
      SCOPED_TRACE(testing::Message() << to_string(kind) << (hook ? ", step hook" : ""));
      double latest = 0;  // the latest time f was evaluated at
      IntegratorSettings settings;
      settings.kind = kind;
      settings.rtol = 1e-9;
      settings.atol = 1e-10;
      Integrator integrator(
          1,
          [&latest](double t, const double*, double* ydot) {
            latest = std::max(latest, t);
            ydot[0] = 1 + std::max(0.0, t - 0.3);
          },
          settings);
      if (hook) integrator.set_step_hook([](double, const double*, const double*) {});
      integrator.reset(0, Eigen::VectorXd::Zero(1));
      Eigen::VectorXd y(1);
      integrator.advance_to(0.25, y, 0.3);
      EXPECT_LE(latest, 0.3);
      integrator.advance_to(0.3, y, 0.3);
      EXPECT_LE(latest, 0.3 * (1 + 1e-12));
      EXPECT_NEAR(y[0], 0.3, 1e-12);  // f = 1 up to the kink: exact but for rounding
      const auto exact = [](double t) { return t + 0.5 * (t - 0.3) * (t - 0.3); };
      for (const double t : {0.35, 0.5, 1.0}) {
        integrator.advance_to(t, y);
        EXPECT_EQ(integrator.time(), t);
        // The global error of rtol-controlled steps, the first of which still carry the
        // multistep history from before the kink: a few times rtol |y| (3.9e-9 at t = 0.35
        // for BDF when written), bounded by 100 rtol |y|. A return of y(0.3) would be off by
        // at least 0.05, 1e5 times more.
        EXPECT_NEAR(y[0], exact(t), 100 * settings.rtol * exact(t)) << "t = " << t;
      }
    }
  }
}

// Located mode switches: y' = +1 (mode up) or -1 (mode down) with the event function 1 - y
// going up and y + 1 going down, a triangle wave between -1 and 1 from y(0) = 0 (period 4).
// Each switch must be located and the integration restarted there: the exact solution is
// piecewise linear, so only the located times' error (the root finder's ~100 ulp of t) and
// rounding remain. Outputs every 0.25 s fall before, on and after switches, so that with the
// step hook a switch found past an output waits for the next call. Counts go on across the
// restarts.
TEST(Integrator, LocatesModeSwitchesAndRestartsThere) {
  for (const IntegratorKind kind :
       {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk, IntegratorKind::fixed_step}) {
    for (const bool hook : {false, true}) {
      SCOPED_TRACE(testing::Message() << to_string(kind) << (hook ? ", step hook" : ""));
      bool up = true;
      IntegratorSettings settings;
      settings.kind = kind;
      settings.rtol = 1e-10;
      settings.atol = 1e-12;
      settings.fixed_step = 0.01;
      Integrator integrator(
          1, [&up](double, const double*, double* ydot) { ydot[0] = up ? 1.0 : -1.0; }, settings);
      EventSupport events;
      events.count = 1;
      events.evaluate = [&up](double, const double* y, double* g) {
        g[0] = up ? 1 - y[0] : y[0] + 1;
      };
      std::vector<double> switch_times;
      events.switch_modes = [&](double t, const double*, const int* falling) {
        if (!falling[0]) return false;
        up = !up;
        switch_times.push_back(t);
        return true;
      };
      integrator.set_events(events);
      double last_hook_time = 0;
      if (hook) {
        integrator.set_step_hook([&](double t, const double*, const double*) {
          EXPECT_GT(t, last_hook_time);  // the history only moves forward
          last_hook_time = t;
        });
      }
      integrator.reset(0, Eigen::VectorXd::Zero(1));
      const auto exact = [](double t) {
        const double phase = std::fmod(t + 1, 4.0);  // 0 at y = -1 going up
        return phase < 2 ? phase - 1 : 3 - phase;
      };
      Eigen::VectorXd y(1);
      for (int k = 1; k <= 40; ++k) {
        const double t = 0.25 * k;
        ASSERT_NO_THROW(integrator.advance_to(t, y)) << "t = " << t;
        EXPECT_NEAR(y[0], exact(t), 1e-9) << "t = " << t;
      }
      ASSERT_EQ(switch_times.size(), 5u);
      for (size_t i = 0; i < switch_times.size(); ++i)
        EXPECT_NEAR(switch_times[i], 1.0 + 2.0 * static_cast<double>(i), 1e-10);
      const IntegratorStats stats = integrator.stats();
      EXPECT_EQ(stats.events, 5);
      EXPECT_GT(stats.event_evaluations, 0);
      // More steps than the last stretch alone would take: the counters were not zeroed by the
      // restarts (the fixed step takes 100 a second).
      if (kind == IntegratorKind::fixed_step) {
        EXPECT_GE(stats.steps, 1000);
      }
      EXPECT_GT(stats.steps, 5);
    }
  }
}

// Only falls through 0 switch: an event function that starts at 0 and rises reports nothing.
TEST(Integrator, RisingEventFunctionsDoNotSwitch) {
  for (const IntegratorKind kind : {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk}) {
    SCOPED_TRACE(to_string(kind));
    IntegratorSettings settings;
    settings.kind = kind;
    Integrator integrator(
        1, [](double, const double*, double* ydot) { ydot[0] = 1; }, settings);
    EventSupport events;
    events.count = 1;
    events.evaluate = [](double, const double* y, double* g) { g[0] = y[0]; };
    int calls = 0;
    events.switch_modes = [&calls](double, const double*, const int*) { return ++calls > 0; };
    integrator.set_events(events);
    integrator.reset(0, Eigen::VectorXd::Zero(1));
    Eigen::VectorXd y(1);
    integrator.advance_to(1.0, y);
    EXPECT_EQ(calls, 0);
    EXPECT_NEAR(y[0], 1.0, 1e-9);
  }
}

// A Zeno cascade of switches ends: the triangle wave (slope 1) between -a and a with
// a = (1 - t) / 2 switches ever faster as t nears 1, each half-period a third of the one
// before (infinitely many switches before t = 1). The root finder's resolution (about 100 ulp
// of t) ends it after some 30 switches, when a half-period falls below it (30 and 15-16 when
// written, CVODE and ERK), with or without the step hook; the run then either goes on past
// t = 1 or stops with an IntegrationError (a cascade longer than max_steps does).
TEST(Integrator, ZenoSwitchesEnd) {
  for (const IntegratorKind kind : {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk}) {
    for (const bool hook : {false, true}) {
      SCOPED_TRACE(testing::Message() << to_string(kind) << (hook ? ", step hook" : ""));
      bool up = true;
      IntegratorSettings settings;
      settings.kind = kind;
      settings.max_steps = 2000;
      Integrator integrator(
          1, [&up](double, const double*, double* ydot) { ydot[0] = up ? 1.0 : -1.0; }, settings);
      EventSupport events;
      events.count = 1;
      events.evaluate = [&up](double t, const double* y, double* g) {
        g[0] = up ? 0.5 * (1 - t) - y[0] : y[0] + 0.5 * (1 - t);
      };
      long switches = 0;
      events.switch_modes = [&](double, const double*, const int* falling) {
        if (!falling[0]) return false;
        up = !up;
        ++switches;
        return true;
      };
      integrator.set_events(events);
      if (hook) integrator.set_step_hook([](double, const double*, const double*) {});
      integrator.reset(0, Eigen::VectorXd::Zero(1));
      Eigen::VectorXd y(1);
      try {
        integrator.advance_to(2.0, y);
      } catch (const IntegrationError&) {
      }
      EXPECT_GT(switches, 5);
      EXPECT_LE(switches, 100);
    }
  }
}

}  // namespace
}  // namespace allmin
