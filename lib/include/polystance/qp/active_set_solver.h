#pragma once
/// \file Dense dual active-set QP solver of Goldfarb–Idnani type (the QL/quadprog family), the
/// paper-like baseline and cross-check of the interior point (spec/qp.md QP-011).

#include <string>

#include "polystance/qp/qp_problem.h"
#include "polystance/qp/qp_solution.h"

namespace polystance {

/// Starts from the unconstrained minimizer −P⁻¹q and adds violated constraints one at a time,
/// keeping dual feasibility; J = L⁻ᵀQ and the triangular R of the active normals are updated by
/// Givens rotations. Needs P positive definite: a Cholesky failure gives kInvalidProblem unless
/// Options::regularization > 0, which solves with P + ρI and reports against the original data.
/// Infeasibility is exact: a violated constraint whose normal lies in the cone of the active
/// ones yields the Farkas vector directly.
class QpActiveSetSolver {
 public:
  struct Options {
    double eps_abs = 1e-9;       ///< final check r ≤ eps_abs + eps_rel·scale (QP-003)
    double eps_rel = 1e-10;      ///< relative part of the same test
    double feasibility_tolerance = 1e-10;  ///< constraint k violated when n̂_kᵀx − b̂_k < −tol·(1 + |b̂_k|), ‖n̂_k‖ = 1
    double eps_primal_infeasible = 1e-8;   ///< re-check of the Farkas vector, as QP-005
    double regularization = 0.0;  ///< ρ ≥ 0 in P + ρI; 0 refuses a P that is not PD
    int max_iterations = 0;       ///< constraint additions and drops; 0 means 10·(n + number of sides) + 100
    int max_dimension = 3000;     ///< n above this is refused as kInvalidProblem (dense O(n²) memory)

    bool Validate(std::string* why) const;
  };

  QpActiveSetSolver();
  explicit QpActiveSetSolver(Options options);

  /// Throws std::invalid_argument on a QP-001 contract violation.
  const QpSummary& Solve(const QpProblem& problem);

  const QpSolution& solution() const { return solution_; }
  const QpSummary& summary() const { return summary_; }
  const Options& options() const { return options_; }

 private:
  Options options_;
  QpSolution solution_;
  QpSummary summary_;
};

}  // namespace polystance
