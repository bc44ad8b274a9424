#include "allmin/controllers/controller_spec.hpp"

namespace allmin {

std::shared_ptr<Controller> make_controller(const ControllerSpec& spec) {
  if (spec.kind == ControllerKind::reflex) {
    return std::make_shared<ReflexController>(spec.muscles, spec.reflex, spec.delay);
  }
  return std::make_shared<LambdaController>(spec.muscles, spec.lambda, spec.delay,
                                            spec.kind == ControllerKind::hybrid);
}

}  // namespace allmin
