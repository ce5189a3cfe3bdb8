// The simplex instantiated for double (spec/lp.md); other number types instantiate
// polystance/lp/simplex_impl.h in their own translation unit.
#include "polystance/lp/simplex_impl.h"

namespace polystance {

const char* ToString(LpStatus status) {
  switch (status) {
    case LpStatus::kOptimal: return "optimal";
    case LpStatus::kInfeasible: return "infeasible";
    case LpStatus::kUnbounded: return "unbounded";
    case LpStatus::kIterationLimit: return "iteration_limit";
    case LpStatus::kNumericalFailure: return "numerical_failure";
    case LpStatus::kInvalidOptions: return "invalid_options";
    case LpStatus::kNotRun: return "not_run";
  }
  return "unknown";
}

const char* ToString(VariableStatus status) {
  switch (status) {
    case VariableStatus::kBasic: return "basic";
    case VariableStatus::kAtLower: return "at_lower";
    case VariableStatus::kAtUpper: return "at_upper";
    case VariableStatus::kFree: return "free";
  }
  return "unknown";
}

template class Simplex<double>;

}  // namespace polystance
