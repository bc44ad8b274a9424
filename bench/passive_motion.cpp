#include "passive_motion.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <utility>

#include "allmin/multibody/dynamics.hpp"
#include "bench_states.hpp"

namespace allmin::bench {

struct OursPassive::Impl {
  explicit Impl(const IntegratorSettings& settings)
      : model(bundled_model()),
        data(model),
        zero(Eigen::VectorXd::Zero(model.nv)),
        integrator(
            2 * model.nv,
            [this](double, const double* state, double* ydot) {
              const int nv = model.nv;
              const Eigen::Map<const Eigen::VectorXd> q(state, nv), qd(state + nv, nv);
              Eigen::Map<Eigen::VectorXd>(ydot, nv) = qd;
              Eigen::Map<Eigen::VectorXd>(ydot + nv, nv) =
                  forward_dynamics(model, data, q, qd, zero);
            },
            settings),
        y0(2 * model.nv),
        y(2 * model.nv),
        samples(kPassiveSamples, Eigen::VectorXd(model.nv)) {}

  const Model& model;
  Data data;
  Eigen::VectorXd zero;
  Integrator integrator;
  Eigen::VectorXd y0, y;
  std::vector<Eigen::VectorXd> samples;
};

OursPassive::OursPassive(const IntegratorSettings& settings)
    : impl_(std::make_unique<Impl>(settings)) {}
OursPassive::~OursPassive() = default;

const std::vector<Eigen::VectorXd>& OursPassive::run() {
  Impl& s = *impl_;
  const PassiveMotion& motion = passive_motion();
  s.y0 << motion.q0, motion.qd0;
  s.integrator.reset(0, s.y0);
  for (int k = 0; k < kPassiveSamples; ++k) {
    s.integrator.advance_to(kPassiveSample * (k + 1), s.y);
    s.samples[k] = s.y.head(s.model.nv);
  }
  return s.samples;
}

IntegratorStats OursPassive::stats() const {
  return impl_->integrator.stats();
}

namespace {

std::vector<Eigen::VectorXd> run_once(const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                                      double tol) {
  // passive_motion() is not built yet here: integrate directly.
  const Model& model = bundled_model();
  Data data(model);
  const int nv = model.nv;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
  Integrator integrator(
      2 * nv,
      [&](double, const double* y, double* ydot) {
        const Eigen::Map<const Eigen::VectorXd> q(y, nv), qd(y + nv, nv);
        Eigen::Map<Eigen::VectorXd>(ydot, nv) = qd;
        Eigen::Map<Eigen::VectorXd>(ydot + nv, nv) = forward_dynamics(model, data, q, qd, zero);
      },
      erk_settings(tol));
  Eigen::VectorXd y0(2 * nv), y(2 * nv);
  y0 << q0, qd0;
  integrator.reset(0, y0);
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < kPassiveSamples; ++k) {
    integrator.advance_to(kPassiveSample * (k + 1), y);
    out.push_back(y.head(nv));
  }
  return out;
}

}  // namespace

const PassiveMotion& passive_motion() {
  static const PassiveMotion motion = [] {
    PassiveMotion m;
    std::mt19937 rng(2026);
    test::random_state(bundled_model(), rng, m.q0, m.qd0, 1.0);
    m.reference = run_once(m.q0, m.qd0, 1e-12);
    const std::vector<Eigen::VectorXd> tighter = run_once(m.q0, m.qd0, 1e-13);
    for (int k = 0; k < kPassiveSamples; ++k) {
      m.reference_error =
          std::max(m.reference_error, (m.reference[k] - tighter[k]).cwiseAbs().maxCoeff());
    }
    std::fprintf(stderr, "passive motion: reference ERK 1e-12, its difference to 1e-13 %.1e rad\n",
                 m.reference_error);
    return m;
  }();
  return motion;
}

double max_q_error(const std::vector<Eigen::VectorXd>& q) {
  const PassiveMotion& motion = passive_motion();
  double e = 0;
  for (int k = 0; k < kPassiveSamples; ++k) {
    const double d = (q[k] - motion.reference[k]).cwiseAbs().maxCoeff();
    if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
    e = std::max(e, d);
  }
  return e;
}

IntegratorSettings erk_settings(double tol) {
  IntegratorSettings s;
  s.kind = IntegratorKind::arkode_erk;
  s.rtol = s.atol = tol;
  return s;
}

IntegratorSettings fixed_step_settings(double step) {
  IntegratorSettings s;
  s.kind = IntegratorKind::fixed_step;
  s.fixed_step = step;
  return s;
}

double ours_error(const IntegratorSettings& settings) {
  static std::map<std::pair<int, double>, double> cache;
  const double key =
      settings.kind == IntegratorKind::fixed_step ? settings.fixed_step : settings.rtol;
  const auto [it, inserted] = cache.try_emplace({static_cast<int>(settings.kind), key}, 0.0);
  if (inserted) {
    try {
      OursPassive ours(settings);
      it->second = max_q_error(ours.run());
    } catch (const IntegrationError&) {
      it->second = std::numeric_limits<double>::infinity();
    }
  }
  return it->second;
}

Match match_erk(double target_error) {
  Match m;
  for (int k = 8; k <= 96 && !m.found; ++k) {
    m.settings = erk_settings(std::pow(10.0, -k / 8.0));
    m.error = ours_error(m.settings);
    m.found = m.error <= target_error;
  }
  return m;
}

Match match_fixed_step(double target_error) {
  Match m;
  for (int n = 1; n <= 400 && !m.found; ++n) {
    m.settings = fixed_step_settings(kPassiveSample / n);
    m.error = ours_error(m.settings);
    m.found = m.error <= target_error;
  }
  return m;
}

std::string describe(const IntegratorSettings& s) {
  char text[80];
  if (s.kind == IntegratorKind::fixed_step) {
    std::snprintf(text, sizeof text, "fixed RK4 h=%.3g ms", 1e3 * s.fixed_step);
  } else {
    std::snprintf(text, sizeof text, "%s rtol=atol=%.2g",
                  s.kind == IntegratorKind::arkode_erk ? "ERK" : "BDF", s.rtol);
  }
  return text;
}

}  // namespace allmin::bench
