// Stretch reflex (LS-DYNA muscle material v2.0, reference muscle-model.md section 4): a muscle's
// u switches to 1 when its delayed CE strain (l_CE(t-delay) - l_ref) / l_ref exceeds the
// threshold and stays 1 while the strain stays >= 0; otherwise the muscle keeps its open-loop
// stimulation. The latch is a state of the controller: it advances only on accepted steps
// (ControllerSet::accept_step), and a right-hand side at time t starts from the latch of the
// last accepted step before t and applies the switching rule to its own delayed strain. A
// crossing of both thresholds within one step is not seen (steps are short against a reflex).
#pragma once

#include <limits>

#include "allmin/controllers/controller.hpp"

namespace allmin {

struct ReflexParameters {
  double threshold = 0.05;                                      // strain
  double reference = std::numeric_limits<double>::quiet_NaN();  // l_ref [m]; NaN: initial l_CE
};

class ReflexController : public Controller {
 public:
  // `parameters`: one entry per muscle (muscles() order), or one for all.
  ReflexController(std::vector<int> muscles, std::vector<ReflexParameters> parameters,
                   double delay);

  std::string kind() const override { return "reflex"; }
  const std::vector<ReflexParameters>& parameters() const { return parameters_; }
  // Per muscle: latched at the last accepted step.
  const std::vector<char>& latched() const { return latched_; }

  void start(const Model& model, const ControllerInput& initial, bool first) override;
  void accept(const Model& model, const ControllerInput& in) override;
  bool needs_accepted_steps() const override { return true; }  // the latch
  void command(const Model& model, const ControllerInput& in, Eigen::VectorXd& u) override;

 private:
  bool triggered(int i, double lce, bool latched) const;

  std::vector<ReflexParameters> parameters_;
  // The latch after the last accepted step (at accepted_time_) and before it: an evaluation at
  // an output time inside the last step starts from the one before.
  std::vector<char> latched_, latched_before_;
  double accepted_time_ = -std::numeric_limits<double>::infinity();
};

}  // namespace allmin
