#include "allmin/scenario/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "allmin/scenario/results_schema.hpp"
#include "allmin/simulation/state.hpp"

namespace allmin {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, the body weight's g
constexpr double kDeg = 180 / std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr const char* kRangeHint =
    "the joint left its range of motion: the stimulation or the controller gains may be too "
    "high, or the joint limits are off (forces.joint_limits)";
constexpr const char* kRangeStartHint =
    "initial.posture is outside the range of motion (initial.posture is in degrees)";
constexpr const char* kLceHint =
    "the fibre is far outside its working range: a joint beyond its range, a load or "
    "controller pulling too hard, or an unstable integration (a fixed step too long)";
constexpr const char* kLceStartHint =
    "the initial posture puts the fibre outside its working range (initial.posture is in "
    "degrees)";
constexpr const char* kForceHint =
    "the controller gains may be too high, the muscle is stretched far (see its lce warning), "
    "or the integration is unstable (a fixed step too long)";
constexpr const char* kContactHint =
    "the contact law may be too stiff for the impact, or the vehicle pulse is too harsh";
constexpr const char* kContactStartHint =
    "the body starts deep inside a contact plane: posture given in radians? initial.posture "
    "is in degrees; or the contact geometry (root position, sphere centres) is off";

}  // namespace

RunDiagnostics::RunDiagnostics(const Model& model, const Scenario& scenario, std::ostream* out,
                               DiagnosticLimits limits, RunawayLimits runaway)
    : model_(model), scenario_(scenario), out_(out), limits_(limits), runaway_(runaway) {
  body_weight_ = std::accumulate(model.body_mass.begin(), model.body_mass.end(), 0.0) * kGravity;
  root_nv_ = model.root_nv();
  root_nq_ = model.nq - model.njoint_coordinates();
  // Two slots per joint DoF (below, above), two per muscle for l_CE, one per muscle for F_MTU,
  // one per contact pair; belts and other named forces are added behind them.
  // A zero-width range (the seed's wrist, [0, 0]) marks a DoF held by a passive spring alone,
  // not a range of motion: its slots stay (for the indexing) but cannot trigger.
  q_slots_ = 0;
  for (int d = root_nv_; d < model.nv; ++d) {
    const std::string q = "q/" + model.dof_names[d];
    if (!(model.dof_range_upper[d] > model.dof_range_lower[d])) {
      add_slot(q, "deg", -kInf, false, kRangeHint);
      add_slot(q, "deg", kInf, true, kRangeHint);
      continue;
    }
    add_slot(q, "deg", (model.dof_range_lower[d] - limits_.range_margin) * kDeg, false, kRangeHint,
             kRangeStartHint);
    add_slot(q, "deg", (model.dof_range_upper[d] + limits_.range_margin) * kDeg, true, kRangeHint,
             kRangeStartHint);
  }
  lce_slots_ = static_cast<int>(slots_.size());
  for (int m = 0; m < model.nmuscle(); ++m) {
    const std::string lce = "lce/" + model.muscle_names[m];
    add_slot(lce, "l_CEopt", limits_.lce_min, false, kLceHint, kLceStartHint);
    add_slot(lce, "l_CEopt", limits_.lce_max, true, kLceHint, kLceStartHint);
  }
  force_slots_ = static_cast<int>(slots_.size());
  for (int m = 0; m < model.nmuscle(); ++m) {
    add_slot("f/" + model.muscle_names[m], "N", limits_.muscle_force * model.muscle_params.F_max[m],
             true, kForceHint);
  }
  contact_slots_ = static_cast<int>(slots_.size());
  for (int p = 0; p < static_cast<int>(scenario.contacts.pairs.size()); ++p) {
    add_slot("contact/" + contact_pair_name(scenario.contacts, p) + "/fn", "N",
             limits_.body_weights * body_weight_, true, kContactHint, kContactStartHint);
  }
  const StateLayout layout(model_, scenario_.contacts.nstate(), scenario_.belts.nstate());
  upper_.resize(layout.size);
  lower_.resize(layout.size);
  for (int i = 0; i < layout.size; ++i) upper_[i] = state_bound(i, &lower_[i]);
}

double RunDiagnostics::state_bound(int i, double* lower) const {
  const StateLayout layout(model_, scenario_.contacts.nstate(), scenario_.belts.nstate());
  *lower = -kInf;
  if (i >= layout.contact) return runaway_.position;  // anchors [m], belt free lengths [m]
  if (i >= layout.gamma) return kInf;                 // the calcium level: finite is enough
  if (i >= layout.lce) {
    *lower = 0;  // a fibre has a positive length
    return runaway_.lce * model_.muscle_params.l_CEopt[i - layout.lce];
  }
  if (i >= layout.qd) {
    // A free root's first three speeds are its translation's (kinematics.cpp).
    return i - layout.qd < std::min(root_nv_, 3) ? runaway_.speed : runaway_.angular_speed;
  }
  if (i < root_nq_) return i < 3 ? runaway_.position : runaway_.quaternion;
  return runaway_.angle;
}

void RunDiagnostics::record_stop(RunStop::Kind kind, int index, double t, double value,
                                 double limit) {
  if (stopped()) return;  // the first one is the reason
  stop_ = {kind, index, t, value, limit, !std::isfinite(value)};
}

int RunDiagnostics::add_slot(std::string quantity, std::string unit, double limit, bool upper,
                             std::string hint, std::string start_hint) {
  Slot s;
  s.quantity = std::move(quantity);
  s.unit = std::move(unit);
  s.limit = limit;
  s.upper = upper;
  s.hint = std::move(hint);
  s.start_hint = std::move(start_hint);
  slots_.push_back(std::move(s));
  return static_cast<int>(slots_.size()) - 1;
}

void RunDiagnostics::check(int index, double t, double v) {
  Slot& s = slots_[index];
  if (!(s.upper ? v > s.limit : v < s.limit)) return;
  if (s.seen) {
    if (s.upper ? v > s.worst : v < s.worst) s.worst = v;
    return;
  }
  // The first occurrence: the only path that formats (and may allocate).
  s.seen = true;
  s.time = t;
  s.worst = v;
  s.order = occurrences_++;
  if (t <= 0 && !s.start_hint.empty()) s.hint = s.start_hint;
  if (out_) {
    *out_ << "allmin: warning: t = " << t << " s: " << s.quantity << " = " << v << " " << s.unit
          << (s.upper ? " above " : " below ") << s.limit << " " << s.unit << " (" << s.hint
          << ")\n";
  }
}

int RunDiagnostics::check_state(double t, const double* y) {
  const StateLayout layout(model_, scenario_.contacts.nstate(), scenario_.belts.nstate());
  for (int i = 0; i < layout.size; ++i) {
    if (!std::isfinite(y[i])) {
      record_stop(RunStop::Kind::state, i, t, y[i], upper_[i]);
      return i;
    }
  }
  for (int d = root_nv_; d < model_.nv; ++d) {
    const double q = y[layout.q + root_nq_ + d - root_nv_] * kDeg;
    const int s = q_slots_ + 2 * (d - root_nv_);
    check(s, t, q);
    check(s + 1, t, q);
  }
  const std::vector<double>& l_opt = model_.muscle_params.l_CEopt;
  for (int m = 0; m < model_.nmuscle(); ++m) {
    const double ratio = y[layout.lce + m] / l_opt[m];
    check(lce_slots_ + 2 * m, t, ratio);
    check(lce_slots_ + 2 * m + 1, t, ratio);
  }
  // After the warnings' checks, which record the same state's implausible values.
  for (int i = 0; i < layout.size; ++i) {
    if (std::abs(y[i]) > upper_[i] || y[i] <= lower_[i]) {
      record_stop(RunStop::Kind::state, i, t, y[i], y[i] <= lower_[i] ? lower_[i] : upper_[i]);
      return i;
    }
  }
  return -1;
}

void RunDiagnostics::check_forces(double t, const Data& data, const ContactData& contact) {
  const std::vector<double>& F_max = model_.muscle_params.F_max;
  for (int m = 0; m < model_.nmuscle(); ++m) {
    const double f = std::abs(data.muscle_force[m]);
    check(force_slots_ + m, t, f);
    if (!(f <= runaway_.muscle_force * F_max[m]))
      record_stop(RunStop::Kind::muscle_force, m, t, data.muscle_force[m],
                  runaway_.muscle_force * F_max[m]);
  }
  const double force_bound = runaway_.body_weights * body_weight_;
  for (int p = 0; p < static_cast<int>(scenario_.contacts.pairs.size()); ++p) {
    check(contact_slots_ + p, t, contact.normal_force[p]);
    if (!(std::abs(contact.normal_force[p]) <= force_bound))
      record_stop(RunStop::Kind::contact_force, p, t, contact.normal_force[p], force_bound);
  }
}

int RunDiagnostics::find_force(std::string_view prefix, std::string_view name,
                               std::string_view suffix) const {
  for (int s = contact_slots_; s < static_cast<int>(slots_.size()); ++s) {
    const std::string_view q = slots_[s].quantity;
    if (q.size() == prefix.size() + name.size() + suffix.size() && q.starts_with(prefix) &&
        q.ends_with(suffix) && q.substr(prefix.size(), name.size()) == name)
      return s;
  }
  return -1;
}

void RunDiagnostics::check_force(double t, std::string_view quantity, double force,
                                 std::string_view hint) {
  int index = find_force("", quantity, "");
  if (index < 0) {
    index = add_slot(std::string(quantity), "N", limits_.body_weights * body_weight_, true,
                     std::string(hint));
  }
  check(index, t, std::abs(force));
}

void RunDiagnostics::check_belt_force(double t, std::string_view belt, double force) {
  if (!(std::abs(force) <= runaway_.body_weights * body_weight_) && !stopped()) {
    const std::vector<Belt>& belts = scenario_.belts.belts;
    for (size_t b = 0; b < belts.size(); ++b)
      if (belts[b].name == belt)
        record_stop(RunStop::Kind::belt_force, static_cast<int>(b), t, force,
                    runaway_.body_weights * body_weight_);
  }
  const int index = find_force("belt/", belt, "/force");
  if (index >= 0) {
    check(index, t, std::abs(force));
    return;
  }
  std::string quantity = "belt/";
  quantity.append(belt).append("/force");
  check_force(t, quantity, force);
}

std::string RunDiagnostics::non_finite_reason(double t, const double* y, int i) const {
  const StateLayout layout(model_, scenario_.contacts.nstate(), scenario_.belts.nstate());
  std::ostringstream out;
  out << "at t = " << t << " s: state ";
  if (i >= layout.belt) {
    out << "free length of belt " << scenario_.belts.belts[i - layout.belt].name;
  } else if (i >= layout.contact) {
    static const char* const kAxis[] = {"x", "y", "z"};
    const int pair = (i - layout.contact) / 3;
    out << "contact anchor " << kAxis[(i - layout.contact) % 3] << " of pair "
        << contact_pair_name(scenario_.contacts, pair);
  } else if (i >= layout.gamma) {
    out << "gamma of muscle " << model_.muscle_names[i - layout.gamma];
  } else if (i >= layout.lce) {
    out << "lce of muscle " << model_.muscle_names[i - layout.lce];
  } else if (i >= layout.qd) {
    out << "qd of DoF " << model_.dof_names[i - layout.qd];
  } else if (i >= root_nq_) {
    out << "q of DoF " << model_.dof_names[root_nv_ + i - root_nq_];
  } else {
    out << state_name(model_, i) << " (the root's position)";
  }
  out << " (" << state_name(model_, layout, i) << ") is " << y[i] << " (non-finite)";
  return out.str();
}

std::string RunDiagnostics::stop_quantity() const {
  const StateLayout layout(model_, scenario_.contacts.nstate(), scenario_.belts.nstate());
  switch (stop_.kind) {
    case RunStop::Kind::state:
      return state_name(model_, layout, stop_.index);
    case RunStop::Kind::muscle_force:
      return "f/" + model_.muscle_names[stop_.index];
    case RunStop::Kind::contact_force:
      return "contact/" + contact_pair_name(scenario_.contacts, stop_.index) + "/fn";
    case RunStop::Kind::belt_force:
      return "belt/" + scenario_.belts.belts[stop_.index].name + "/force";
    case RunStop::Kind::none:
      break;
  }
  return {};
}

std::string RunDiagnostics::stop_unit() const {
  if (stop_.kind != RunStop::Kind::state) return "N";
  const StateLayout layout(model_, scenario_.contacts.nstate(), scenario_.belts.nstate());
  const int i = stop_.index;
  if (i >= layout.contact) return "m";  // anchors, belt free lengths
  if (i >= layout.gamma) return "";     // the calcium level
  if (i >= layout.lce) return "m";
  if (i >= layout.qd) return i - layout.qd < std::min(root_nv_, 3) ? "m/s" : "rad/s";
  if (i < root_nq_) return i < 3 ? "m" : "";
  return "rad";
}

std::string RunDiagnostics::stop_reason() const {
  std::ostringstream out;
  const std::string unit = stop_unit();
  const std::string space = unit.empty() ? "" : " ";
  out << "at t = " << stop_.time << " s: ";
  if (stop_.kind != RunStop::Kind::state)
    out << "force ";
  else
    out << "state ";
  out << "'" << stop_quantity() << "' is " << stop_.value << space << unit;
  if (stop_.non_finite) {
    out << " (non-finite)";
    return out.str();
  }
  if (stop_.kind == RunStop::Kind::state && stop_.value <= lower_[stop_.index])  // l_CE > 0
    out << ", not above its bound of " << stop_.limit << space << unit;
  else
    out << ", beyond its runaway bound |x| <= " << stop_.limit << space << unit;
  out << " (the integration diverged or an input is absurd; docs/simulation.md)";
  return out.str();
}

std::vector<RunWarning> RunDiagnostics::warnings() const {
  std::vector<const Slot*> seen;
  for (const Slot& s : slots_)
    if (s.seen) seen.push_back(&s);
  std::sort(seen.begin(), seen.end(),
            [](const Slot* a, const Slot* b) { return a->order < b->order; });
  std::vector<RunWarning> out;
  for (const Slot* s : seen)
    out.push_back({s->time, s->quantity, s->worst, s->limit, s->unit, s->hint});
  return out;
}

}  // namespace allmin
