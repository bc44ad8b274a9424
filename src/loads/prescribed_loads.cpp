#include "allmin/loads/prescribed_loads.hpp"

namespace allmin {

void apply_prescribed_loads(const Model& model, Data& data,
                            const std::vector<PrescribedLoad>& loads, double t) {
  for (const PrescribedLoad& load : loads) {
    apply_force(model, data, load.body, load.point, load.force.value(t), load.frame);
    apply_torque(model, data, load.body, load.torque.value(t), load.frame);
  }
}

}  // namespace allmin
