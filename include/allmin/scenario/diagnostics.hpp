// Run diagnostics: physical and physiological plausibility checks during a scenario run.
//   a joint coordinate beyond its range of motion (Model::dof_range_lower/upper) by more than
//   5 deg (not for a zero-width range, the seed's passive-spring wrist); l_CE / l_CEopt outside
//   [0.3, 2]; |F_MTU| above 2 F_max; a contact normal force or a belt force (check_force) above 20
//   body weights (total model mass x 9.81 m/s^2).
// Beyond the warnings, a value that cannot come from a sound run stops it (RunawayLimits,
// docs/simulation.md "Runaway bounds"): a non-finite state, or a state or force beyond its
// runaway bound (check_state's return, stopped(); stop_reason() says time, quantity, value).
// Each kind of violation of each quantity (e.g. q/elbow_r_flex_ext above its range) is one
// warning: a line on the given stream at its first occurrence, and one RunWarning with that
// time and the worst value seen (summary.json "warnings"). The checks allocate nothing once
// constructed (check_force only when it first sees a name).
#pragma once

#include <numbers>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "allmin/contact/contact.hpp"
#include "allmin/model/data.hpp"
#include "allmin/model/model.hpp"
#include "allmin/scenario/scenario.hpp"

namespace allmin {

struct RunWarning {
  double time = 0;       // s, the first occurrence
  std::string quantity;  // a results column: q/<dof>, lce/<muscle>, f/<muscle>, contact/<pair>/fn
  double value = 0;      // the worst value seen, in `unit`
  double limit = 0;      // the bound it crossed, in `unit`
  std::string unit;      // deg, l_CEopt, N
  std::string hint;      // what usually causes it
};

// The thresholds (the issue-18 defaults; docs/simulation.md "Run diagnostics").
struct DiagnosticLimits {
  double range_margin = 5 * std::numbers::pi / 180;  // rad beyond the range of motion
  double lce_min = 0.3, lce_max = 2;                 // l_CE / l_CEopt
  double muscle_force = 2;                           // |F_MTU| / F_max
  double body_weights = 20;                          // contact and belt forces / (total mass g)
};

// The runaway bounds: a value beyond them is a diverged integration or an absurd input, never a
// result, and stops the run ("complete": false). Each lies far beyond what a human body does.
struct RunawayLimits {
  // |q| of a joint DoF [rad]: two full turns; every joint's range of motion is within +-pi.
  double angle = 4 * std::numbers::pi;
  // |qd| of a joint DoF or of a free root's rotation [rad/s]: 8x the fastest human joint rotation
  // measured (shoulder internal rotation in baseball pitching, about 7000 deg/s = 122 rad/s;
  // Fleisig et al. 1995).
  double angular_speed = 1000;
  // |x| of a free root's position, a contact anchor, a belt's free length [m]: no scenario
  // moves the body 10 km.
  double position = 1e4;
  // |v| of a free root's translation [m/s]: about 3x the speed of sound.
  double speed = 1000;
  // A free root's quaternion component: a unit quaternion's are within [-1, 1].
  double quaternion = 2;
  // l_CE / l_CEopt above this, or l_CE <= 0: the CE's force-length relation is zero beyond about
  // 1.8 l_CEopt, so 5 l_CEopt means a fibre stretched 400 %.
  double lce = 5;
  // |F_MTU| / F_max: 50x the warning's 2 F_max (eccentric force peaks about 1.8 F_max).
  double muscle_force = 100;
  // A contact normal force or a belt force / body weight: 50x the warning's 20 (crash-test
  // chest and belt loads stay below about 15 body weights).
  double body_weights = 1000;
};

// Why a run stopped on its values: the first non-finite or runaway value (no allocation).
struct RunStop {
  enum class Kind { none, state, muscle_force, contact_force, belt_force };
  Kind kind = Kind::none;
  int index = -1;  // the state, muscle, contact pair or belt
  double time = 0, value = 0, limit = 0;
  bool non_finite = false;
};

class RunDiagnostics {
 public:
  // `out`, if given, receives each warning's line at its first occurrence.
  RunDiagnostics(const Model& model, const Scenario& scenario, std::ostream* out = nullptr,
                 DiagnosticLimits limits = {}, RunawayLimits runaway = {});

  // A state y (StateLayout of the model and the scenario's contacts): joint ranges and l_CE.
  // Returns the index of its first non-finite entry (checked first) or, if none, of its first
  // entry beyond a runaway bound (the stop, recorded), or -1.
  int check_state(double t, const double* y);
  // The stages' results at an output time: F_MTU and the contact normal forces (a runaway one
  // is recorded as the stop).
  void check_forces(double t, const Data& data, const ContactData& contact);
  // A named force [N] against the body-weight limit: the hook for forces the model does not
  // list (registered at first sight, the only call that allocates), e.g. a belt's.
  void check_force(double t, std::string_view quantity, double force,
                   std::string_view hint =
                       "the belt's stiffness or pretension may be too high, "
                       "or the occupant starts away from the seat");
  // A belt's tension [N] as quantity belt/<belt>/force (its results column), at every output
  // time: check_belt_force(t, belt.name, tension). Allocates only at the first call per belt.
  void check_belt_force(double t, std::string_view belt, double force);

  // "at t = 0.1 s: state q of DoF elbow_r_flex_ext is nan": the stop reason for check_state's
  // non-finite entry i.
  std::string non_finite_reason(double t, const double* y, int i) const;

  // Whether a value stopped the run (the first one is kept), what it was, and as a sentence:
  // "at t = 0.1 s: state 'qd/elbow_r_flex_ext' is 1520 rad/s, beyond its runaway bound of
  // 1000 rad/s (...)". The quantity is a results column (state.hpp's state_name for a state).
  bool stopped() const { return stop_.kind != RunStop::Kind::none; }
  const RunStop& stop() const { return stop_; }
  std::string stop_reason() const;
  std::string stop_quantity() const;
  std::string stop_unit() const;

  // The warnings so far, in order of first occurrence.
  std::vector<RunWarning> warnings() const;
  double body_weight() const { return body_weight_; }  // N

 private:
  // One kind of violation of one quantity; `seen` once it occurred.
  struct Slot {
    std::string quantity, unit, hint;
    std::string start_hint;  // instead of `hint` when it occurs at the start (t <= 0)
    double limit = 0;
    bool upper = true;  // worse is larger (else smaller)
    bool seen = false;
    double time = 0, worst = 0;
    long order = 0;  // rank of first occurrence
  };
  // The slot of the named force prefix + name + suffix, or -1.
  int find_force(std::string_view prefix, std::string_view name, std::string_view suffix) const;
  int add_slot(std::string quantity, std::string unit, double limit, bool upper, std::string hint,
               std::string start_hint = {});
  // Records value v of slot s at t if it crosses the slot's limit.
  void check(int s, double t, double v);
  // The runaway bound of state i (infinite for none); `lower` for l_CE's (> 0).
  double state_bound(int i, double* lower) const;
  void record_stop(RunStop::Kind kind, int index, double t, double value, double limit);

  const Model& model_;
  const Scenario& scenario_;
  std::ostream* out_;
  DiagnosticLimits limits_;
  RunawayLimits runaway_;
  RunStop stop_;
  std::vector<double> upper_, lower_;  // runaway bounds per state (|y| <= upper, y > lower)
  double body_weight_ = 0;
  int root_nq_ = 0, root_nv_ = 0;
  int q_slots_ = 0, lce_slots_ = 0, force_slots_ = 0, contact_slots_ = 0;  // first slot of each
  std::vector<Slot> slots_;
  long occurrences_ = 0;
};

}  // namespace allmin
