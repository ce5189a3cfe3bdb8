#pragma once
/// \file Outcome of a QP solve (both backends share it).

#include <string>

namespace polystance {

/// Mathematical outcomes of a QP solve; never exceptions (CONVENTIONS.md, tier 3).
enum class QpStatus {
  kSolved,            ///< all three tolerances met, checked on the unscaled data
  kSolvedInaccurate,  ///< stopped early with residuals within the relaxed tolerance
  kPrimalInfeasible,  ///< a primal Farkas certificate (y, w) passed its check
  kDualInfeasible,    ///< a dual ray d (Pd = 0, qᵀd < 0, Ad in the recession cone) passed its check
  kMaxIterations,     ///< iteration cap reached, no other conclusion
  kNumericalFailure,  ///< factorization or step failed beyond recovery
  kInvalidProblem,    ///< problem outside the solver's domain (e.g. l > u, P not PD for active set)
  kInvalidOptions,    ///< Options::Validate failed; the solver did not run
  kNotRun,            ///< Solve was not called
};

/// snake_case name: `solved`, `solved_inaccurate`, `primal_infeasible`, … (DESIGN.md §8).
std::string ToString(QpStatus status);

}  // namespace polystance
