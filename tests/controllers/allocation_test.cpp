// The controller stage allocates nothing in the right-hand side, and the delay history nothing
// per accepted step once its ring holds the delay window: operator new is counted while a
// flag is set (this binary replaces the global operator new).
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "allmin/controllers/lambda_controller.hpp"
#include "allmin/controllers/reflex_controller.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/simulation/rhs.hpp"
#include "counting_new.hpp"

namespace allmin {
namespace {

TEST(ControllerAllocation, NoneInTheRightHandSideOrPerAcceptedStep) {
  const Model model = load_model(bundled_model_path());
  const StateLayout layout(model);
  const Environment environment;
  Workspace workspace(model, environment);
  ControllerSet& set = workspace.controllers;
  set.add(model, std::make_shared<LambdaController>(
                     std::vector<int>{model.muscle_id("EF_r"), model.muscle_id("EE_r")},
                     std::vector<LambdaParameters>{LambdaParameters{}}, 0.02, true));
  set.add(model, std::make_shared<ReflexController>(std::vector<int>{model.muscle_id("FF_r")},
                                                    std::vector<ReflexParameters>{{}}, 0.025));
  Data data(model);
  VecX y = VecX::Zero(layout.size), ydot(layout.size);
  for (int m = 0; m < model.nmuscle(); ++m) {
    y[layout.lce + m] = model.muscle_params[m].l_CEopt;
    y[layout.gamma + m] = 0.01;
  }
  data.muscle_excitation.setConstant(0.01);
  // l_CE and dl_CE at y, for the history's start (before it, the controllers cannot run).
  evaluate_rhs(model, environment, data, workspace, 0.0, y.data(), ydot.data(),
               ControllerStage::skip);
  set.start(model, 0, data);
  // Fill the 25 ms window with 0.1 ms steps (the ring grows here), then count.
  double t = 0;
  VecX lce = y.segment(layout.lce, model.nmuscle()), dlce = VecX::Zero(model.nmuscle());
  const auto step = [&] {
    t += 1e-4;
    lce.array() += 1e-6;
    dlce.setConstant(1e-2);
    set.accept_step(model, t, lce.data(), dlce.data(), data);
  };
  for (int n = 0; n < 400; ++n) step();
  // The counter sees allocations (the replacement is in effect).
  counting = true;
  int* volatile probe = new int(1);  // volatile: the allocation cannot be elided
  delete probe;
  counting = false;
  ASSERT_EQ(allocations, 1);
  allocations = 0;
  counting = true;
  for (int n = 0; n < 1000; ++n) {
    step();
    evaluate_rhs(model, environment, data, workspace, t + 5e-5, y.data(), ydot.data());
  }
  counting = false;
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace allmin
