// The names of the integrators' options (integrator.hpp), as scenario files and summaries spell
// them.
#include "allmin/simulation/integrator.hpp"

namespace allmin {

std::string_view to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::cvode_bdf:
      return "cvode_bdf";
    case IntegratorKind::arkode_erk:
      return "arkode_erk";
    case IntegratorKind::fixed_step:
      return "fixed_step";
  }
  return "?";
}

std::string_view to_string(JacobianMethod method) {
  return method == JacobianMethod::structured ? "structured" : "difference_quotient";
}

std::string_view to_string(LinearSolverKind kind) {
  return kind == LinearSolverKind::schur ? "schur" : "dense";
}

}  // namespace allmin
