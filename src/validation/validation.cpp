#include "allmin/validation/validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "allmin/joint_limits/joint_limits.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/equilibrium.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "validation/validation_common.hpp"

namespace allmin::validation {
namespace {

using namespace detail;

Check skipped(std::string name, std::string group, std::string reason) {
  Check c;
  c.name = std::move(name);
  c.group = std::move(group);
  c.value = kNaN;
  c.reference = kNaN;
  c.status = CheckStatus::skipped;
  c.detail = std::move(reason);
  return c;
}

void judge(Check& c) {
  c.status = std::isfinite(c.value) && c.value >= c.band_low && c.value <= c.band_high
                 ? CheckStatus::pass
                 : CheckStatus::fail;
}

// ---- Checks -----------------------------------------------------------------------------

void strength_checks(const Model& m, Data& data, Report& report) {
  for (const StrengthCase& s : strength_cases(m)) {
    const std::string name = "strength/" + s.dof_name + "/" + std::string(s.ref->exertion);
    if (s.dof < 0) {
      report.checks.push_back(skipped(name, "strength", "the model has no DoF " + s.dof_name));
      continue;
    }
    const double angle =
        std::clamp(s.ref->angle_deg, range_lower_deg(m, s.dof), range_upper_deg(m, s.dof));
    Eigen::VectorXd q = m.neutral_q();
    set_deg(m, q, s.dof, angle);
    const Strength st =
        isometric_strength(m, data, q, s.dof, std::string(s.ref->muscle_type), s.ref->direction);
    if (st.agonists == 0) {
      report.checks.push_back(
          skipped(name, "strength",
                  "no MTU of type " + std::string(s.ref->muscle_type) + " spans " + s.dof_name));
      continue;
    }
    Check c;
    c.name = name;
    c.group = "strength";
    c.value = st.torque;
    c.unit = "N m";
    std::tie(c.reference, c.reference_sd) = reference_at(s, angle);
    c.band_low = s.ref->band_low * c.reference;
    c.band_high = s.ref->band_high * c.reference;
    c.source = std::string(s.ref->source) + "; " + std::string(s.ref->population);
    c.detail = "at " + s.dof_name + " = " + format("%.1f deg", angle) + " (" +
               format("%.1f deg ", anatomical_sign(s.dof_name) * angle) +
               anatomical_name(s.dof_name) + "); agonist l_CE/l_CEopt " +
               format("%.3f", st.agonist_lce) + ", F/F_max " + format("%.3f", st.agonist_force) +
               "; band " + format("%.1f", s.ref->band_low) + "-" +
               format("%.1f x mean", s.ref->band_high) + " (" + std::string(s.ref->basis) + ")";
    c.dof = s.dof_name;
    c.muscle_type = s.ref->muscle_type;
    c.direction = s.ref->direction;
    c.angle_deg = angle;
    judge(c);
    report.checks.push_back(c);
  }
}

struct Posture {
  std::string_view name;
  std::vector<std::pair<std::string_view, double>> angles;  // DoF pattern, deg
  std::string_view people;
};

std::vector<Posture> postures() {
  return {{"relaxed sitting",
           {{"hip_{s}_flex_ext", -90}, {"knee_{s}_flex_ext", 90}},
           "Riener & Edrich (1999): hip +0.3, knee -3.5, ankle -0.1 N m at hip 90, knee 90 deg"},
          {"standing", {}, "Riener & Edrich (1999): hip +8.6, knee +10.4, ankle +6.4 N m"}};
}

void posture_checks(const Model& m, Data& data, Report& report) {
  Eigen::VectorXd pee(m.nmuscle());
  for (const Posture& p : postures()) {
    Eigen::VectorXd q = m.neutral_q();
    for (const auto& [pattern, deg] : p.angles)
      for (const std::string& name : expand(pattern)) set_deg(m, q, find_dof(m, name), deg);
    const std::string tag = std::string(p.name);

    const Eigen::VectorXd tau = passive_generalized_forces(m, data, q, &pee);
    Check moment;
    moment.name = "passive_moment/" + tag;
    moment.group = "passive_moment";
    moment.unit = "N m";
    moment.reference = kNaN;
    moment.band_low = 0;
    moment.band_high = kMaxPassiveMomentInPosture;
    moment.source = std::string(kRienerEdrich);
    int worst = -1;
    for (int d = m.root_nv(); d < m.nv; ++d)
      if (worst < 0 || std::abs(tau[d]) > std::abs(tau[worst])) worst = d;
    moment.value = worst < 0 ? 0.0 : std::abs(tau[worst]);
    moment.detail = "largest |moment| of all DoFs (muscles at a = 0.01 and joint limits)" +
                    (worst < 0 ? std::string() : ": " + m.dof_names[worst]) +
                    "; people: " + std::string(p.people);
    judge(moment);
    report.checks.push_back(moment);

    Check force;
    force.name = "passive_force/" + tag;
    force.group = "passive_force";
    force.unit = "F_PEE/F_max";
    force.reference = kNaN;
    force.band_low = 0;
    force.band_high = kMaxPassiveForceInPosture;
    force.source = "allmin calibration band (docs/validation.md)";
    int worst_muscle = -1;
    double worst_ratio = 0;
    for (int i = 0; i < m.nmuscle(); ++i) {
      const double r = pee[i] / m.muscle_params[i].F_max;
      if (worst_muscle < 0 || r > worst_ratio) worst_muscle = i, worst_ratio = r;
    }
    force.value = worst_ratio;
    force.detail = worst_muscle < 0
                       ? "no muscles"
                       : "largest: " + m.muscle_names[worst_muscle] + ", l_CE/l_CEopt " +
                             format("%.3f", data.muscle_lce[worst_muscle] /
                                                m.muscle_params[worst_muscle].l_CEopt);
    judge(force);
    report.checks.push_back(force);
  }
}

void operating_range_checks(const Model& m, Data& data, Report& report) {
  Eigen::VectorXd pee(m.nmuscle());
  const Eigen::VectorXd activity = Eigen::VectorXd::Constant(m.nmuscle(), kRelaxedActivity);
  for (int d = m.root_nv(); d < m.nv; ++d) {
    const std::vector<int> muscles = muscles_spanning(m, d);
    if (muscles.empty()) continue;  // e.g. the wrists: no muscles, nothing to check
    const auto [lo, hi] = mid_range_deg(m, d);
    double worst = 0, lce_min = std::numeric_limits<double>::infinity(), lce_max = 0;
    std::string worst_where;
    for (double deg : samples(lo, hi, kRangeSamples)) {
      Eigen::VectorXd q = m.neutral_q();
      set_deg(m, q, d, deg);
      static_muscles(m, data, q, activity, pee);
      for (int i : muscles) {
        const double r = pee[i] / m.muscle_params[i].F_max;
        const double lce = data.muscle_lce[i] / m.muscle_params[i].l_CEopt;
        lce_min = std::min(lce_min, lce);
        lce_max = std::max(lce_max, lce);
        if (worst_where.empty() || r > worst)
          worst = r, worst_where = m.muscle_names[i] + format(" at %.1f deg", deg);
      }
    }
    Check c;
    c.name = "operating_range/" + m.dof_names[d];
    c.group = "operating_range";
    c.unit = "F_PEE/F_max";
    c.value = worst;
    c.reference = kNaN;
    c.band_low = 0;
    c.band_high = kMaxPassiveForceInMidRange;
    c.source = "allmin calibration band (docs/validation.md)";
    c.detail = "middle 80 % of the range, " + format("%.1f", lo) + format("...%.1f deg", hi) +
               ", a = 0.01: l_CE/l_CEopt " + format("%.2f", lce_min) + format("...%.2f", lce_max) +
               "; largest passive force " + worst_where;
    judge(c);
    report.checks.push_back(c);
  }
}

void passive_curve_checks(const Model& m, Data& data, Report& report) {
  for (const PassiveCurveSetup& setup : kPassiveCurves) {
    for (const std::string& name : expand(setup.dof)) {
      const std::string check_name = "passive_curve/" + name;
      const int d = find_dof(m, name);
      if (d < 0) {
        report.checks.push_back(
            skipped(check_name, "passive_curve", "the model has no DoF " + name));
        continue;
      }
      const auto [mid_lo, mid_hi] = mid_range_deg(m, d);
      const double lo = std::max(mid_lo, setup.lower_deg), hi = std::min(mid_hi, setup.upper_deg);
      if (lo >= hi) {
        report.checks.push_back(skipped(check_name, "passive_curve",
                                        "the DoF's range does not meet the measured region"));
        continue;
      }
      double worst = 0, worst_deg = lo, worst_model = 0, worst_ref = 0;
      for (double deg : samples(lo, hi, kRangeSamples)) {
        Eigen::VectorXd q = m.neutral_q();
        set_deg(m, q, find_dof(m, partner_dof(name, setup.other_dof)), setup.other_deg);
        set_deg(m, q, d, deg);
        const double model_value = passive_generalized_forces(m, data, q)[d];
        const double ref = riener_edrich_along_q(m, q, name);
        if (std::abs(model_value - ref) >= worst)
          worst = std::abs(model_value - ref), worst_deg = deg, worst_model = model_value,
          worst_ref = ref;
      }
      Check c;
      c.name = check_name;
      c.group = "passive_curve";
      c.unit = "N m";
      c.value = worst;
      c.reference = kNaN;
      c.band_low = 0;
      c.band_high = kMaxPassiveCurveDeviation;
      c.source = std::string(kRienerEdrich);
      const int sign = anatomical_sign(name);
      c.detail = "largest |model - published| over " + format("%.1f", lo) +
                 format("...%.1f deg", hi) + " with " + partner_dof(name, setup.other_dof) +
                 format(" = %.0f deg", setup.other_deg) + ": at " + format("%.1f deg", worst_deg) +
                 ", model " + format("%+.1f", sign * worst_model) + ", published " +
                 format("%+.1f N m toward ", sign * worst_ref) + anatomical_name(name);
      judge(c);
      report.checks.push_back(c);
    }
  }
}

// The sign of a muscle's moment arm that its role requires: the exertion a strength
// reference names it the agonist of (-direction, since F > 0 drives q by -dL/dq F), else 0.
int required_drive(const Model& m, int muscle, const std::string& dof) {
  for (const StrengthReference& ref : strength_references())
    if (ref.muscle_type == m.muscle_type[muscle] && matches(ref.dof, dof)) return ref.direction;
  return 0;
}

void sign_checks(const Model& m, Data& data, Report& report) {
  constexpr double kMinMomentArm = 1e-4;  // m: below 0.1 mm a muscle has no lever on the DoF
  for (int d = m.root_nv(); d < m.nv; ++d) {
    const std::vector<int> muscles = muscles_spanning(m, d);
    if (muscles.empty()) continue;
    // Postures: the DoF over its whole range, each other DoF of the joint at zero and at its
    // range ends.
    std::vector<Eigen::VectorXd> poses;
    const int joint = m.dof_joint[d];
    std::vector<int> others;
    for (int k = 0; joint >= 0 && k < m.joint_dofnum[joint]; ++k)
      if (m.joint_dofadr[joint] + k != d) others.push_back(m.joint_dofadr[joint] + k);
    for (double deg : samples(range_lower_deg(m, d), range_upper_deg(m, d), kRangeSamples)) {
      Eigen::VectorXd q = m.neutral_q();
      set_deg(m, q, d, deg);
      poses.push_back(q);
      for (int o : others)
        for (double other : {range_lower_deg(m, o), range_upper_deg(m, o)}) {
          Eigen::VectorXd qo = q;
          set_deg(m, qo, o, other);
          poses.push_back(qo);
        }
    }
    std::vector<double> margin(m.nmuscle(), std::numeric_limits<double>::infinity());
    std::vector<int> drive(m.nmuscle(), 0);
    for (int i : muscles) drive[i] = required_drive(m, i, m.dof_names[d]);
    bool first = true;
    for (const Eigen::VectorXd& q : poses) {
      kinematics_position(m, data, q);
      muscle_paths(m, data);
      for (int i : muscles) {
        const double arm = data.muscle_moment_arm(i, d);
        if (first && drive[i] == 0) drive[i] = arm < 0 ? +1 : -1;  // no role: keep its sign
        margin[i] = std::min(margin[i], -drive[i] * arm);
      }
      first = false;
    }
    Check c;
    c.name = "sign/" + m.dof_names[d];
    c.group = "sign";
    c.unit = "cm";
    c.reference = kNaN;
    c.band_low = kMinMomentArm * 100;
    c.band_high = std::numeric_limits<double>::infinity();
    c.source = "seed: an agonist-antagonist pair per DoF (Schmitt et al. 2019)";
    bool positive = false, negative = false;
    double smallest = std::numeric_limits<double>::infinity();
    std::string worst, roles;
    for (int i : muscles) {
      if (margin[i] < smallest) smallest = margin[i], worst = m.muscle_names[i];
      if (margin[i] >= kMinMomentArm) (drive[i] > 0 ? positive : negative) = true;
      roles += (roles.empty() ? "" : ", ") + m.muscle_names[i] + (drive[i] > 0 ? " +" : " -");
    }
    c.value = smallest * 100;
    c.detail = "smallest moment arm in the muscle's own direction over the range: " + worst +
               "; drives (+/-): " + roles;
    judge(c);
    if (!positive || !negative) {
      c.status = CheckStatus::fail;
      c.detail += positive ? "; no muscle drives it negative" : "; no muscle drives it positive";
    }
    report.checks.push_back(c);
  }
}

}  // namespace

int q_index(const Model& model, int dof) {
  return dof + (model.nq - model.nv);
}

void static_muscles(const Model& model, Data& data, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& activity, Eigen::VectorXd& pee) {
  kinematics_position(model, data, q);
  muscle_paths(model, data);
  for (int i = 0; i < model.nmuscle(); ++i) {
    const StaticMtu mtu = static_mtu(model.muscle_constants[i], data.muscle_length[i], activity[i]);
    data.muscle_lce[i] = mtu.equilibrium.l_CE;
    data.muscle_force[i] = mtu.F_MTU;
    pee[i] = mtu.F_PEE;
  }
  muscle_generalized_forces(model, data);
}

Eigen::VectorXd passive_generalized_forces(const Model& model, Data& data, const Eigen::VectorXd& q,
                                           Eigen::VectorXd* pee) {
  Eigen::VectorXd scratch;
  Eigen::VectorXd& forces = pee != nullptr ? *pee : scratch;
  forces.resize(model.nmuscle());
  static_muscles(model, data, q, Eigen::VectorXd::Constant(model.nmuscle(), kRelaxedActivity),
                 forces);
  Eigen::VectorXd limits(model.nv);
  joint_limit_forces(model, q, Eigen::VectorXd::Zero(model.nv), limits);
  return data.muscle_generalized_force + limits;
}

Strength isometric_strength(const Model& model, Data& data, const Eigen::VectorXd& q, int dof,
                            const std::string& type, int direction) {
  Eigen::VectorXd activity = Eigen::VectorXd::Constant(model.nmuscle(), kRelaxedActivity);
  Strength out;
  int first = -1;
  for (int i = 0; i < model.nmuscle(); ++i)
    if (model.muscle_type[i] == type && spans(model, i, dof)) {
      activity[i] = kFullActivity;
      if (first < 0) first = i;
      ++out.agonists;
    }
  Eigen::VectorXd pee(model.nmuscle());
  static_muscles(model, data, q, activity, pee);
  out.torque = direction * data.muscle_generalized_force[dof];
  if (first >= 0) {
    out.agonist_lce = data.muscle_lce[first] / model.muscle_params[first].l_CEopt;
    out.agonist_force = data.muscle_force[first] / model.muscle_params[first].F_max;
  }
  return out;
}

bool Report::passed() const {
  return std::none_of(checks.begin(), checks.end(),
                      [](const Check& c) { return c.status == CheckStatus::fail; });
}

Report validate(const Model& model, bool with_curves) {
  Data data(model);
  Report report;
  strength_checks(model, data, report);
  posture_checks(model, data, report);
  passive_curve_checks(model, data, report);
  operating_range_checks(model, data, report);
  sign_checks(model, data, report);
  if (with_curves) detail::add_curves(model, data, report);
  return report;
}

std::string_view to_string(CheckStatus status) {
  switch (status) {
    case CheckStatus::pass:
      return "pass";
    case CheckStatus::fail:
      return "fail";
    case CheckStatus::skipped:
      return "skipped";
  }
  return "?";
}

}  // namespace allmin::validation
