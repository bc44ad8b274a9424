#include "allmin/controllers/reflex_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace allmin {

ReflexController::ReflexController(std::vector<int> muscles,
                                   std::vector<ReflexParameters> parameters, double delay)
    : Controller(std::move(muscles), delay), parameters_(std::move(parameters)) {
  const size_t n = this->muscles().size();
  if (parameters_.size() == 1) parameters_.assign(n, parameters_[0]);
  if (parameters_.size() != n) {
    throw std::invalid_argument("reflex controller: " + std::to_string(parameters_.size()) +
                                " parameter sets for " + std::to_string(n) + " muscles");
  }
  for (const ReflexParameters& p : parameters_) {
    if (!(p.threshold > 0) || !std::isfinite(p.threshold)) {
      throw std::invalid_argument("reflex controller: the threshold must be a positive strain");
    }
    if (!std::isnan(p.reference) && !(p.reference > 0 && std::isfinite(p.reference))) {
      throw std::invalid_argument("reflex controller: the reference must be a positive length");
    }
  }
  latched_.assign(n, 0);
  latched_before_.assign(n, 0);
}

void ReflexController::start(const Model&, const ControllerInput& initial, bool first) {
  if (first) {
    for (size_t i = 0; i < parameters_.size(); ++i) {
      if (std::isnan(parameters_[i].reference))
        parameters_[i].reference = initial.lce[muscles()[i]];
    }
  }
  latched_.assign(latched_.size(), 0);
  latched_before_.assign(latched_.size(), 0);
  accepted_time_ = -std::numeric_limits<double>::infinity();
}

bool ReflexController::triggered(int i, double lce, bool latched) const {
  const ReflexParameters& p = parameters_[i];
  const double strain = (lce - p.reference) / p.reference;
  return strain > p.threshold || (latched && strain >= 0);
}

void ReflexController::accept(const Model&, const ControllerInput& in) {
  latched_before_ = latched_;  // same size: no allocation
  for (size_t i = 0; i < latched_.size(); ++i)
    latched_[i] = triggered(static_cast<int>(i), in.lce[muscles()[i]], latched_[i]);
  accepted_time_ = in.t;
}

void ReflexController::command(const Model&, const ControllerInput& in, Eigen::VectorXd& u) {
  const std::vector<char>& latch = in.t <= accepted_time_ ? latched_before_ : latched_;
  for (size_t i = 0; i < latch.size(); ++i) {
    const int m = muscles()[i];
    if (triggered(static_cast<int>(i), in.lce[m], latch[i])) u[m] = 1;
  }
}

}  // namespace allmin
