#pragma once
/// \file Sparse primal–dual interior-point QP solver (Mehrotra predictor–corrector) on a reduced
/// quasi-definite KKT system factored by SuiteSparse AMD + LDL (spec/qp.md QP-004, QP-007).

#include <memory>
#include <string>

#include <Eigen/Core>

#include "polystance/qp/qp_problem.h"
#include "polystance/qp/qp_solution.h"

namespace polystance {

namespace internal {
struct IpmWorkspace;
}

/// Usage: Setup(problem) once per sparsity pattern (scaling, AMD ordering, symbolic analysis,
/// workspace); Update(problem) for new values on the same pattern; Solve() any number of times.
/// The iteration loop does not allocate.
class QpIpmSolver {
 public:
  struct Options {
    double eps_abs = 1e-9;   ///< r ≤ eps_abs + eps_rel·scale for r_p, r_d and the gap (QP-003)
    double eps_rel = 1e-10;  ///< relative part of the same test
    double eps_inaccurate = 1e-5;  ///< kSolvedInaccurate when r ≤ eps·(1 + scale) at the cap
    double eps_primal_infeasible = 1e-8;  ///< ‖Aᵀy + w‖∞ ≤ eps·|σ(y, w)| (QP-005)
    double eps_dual_infeasible = 1e-8;    ///< ‖Pd‖∞ ≤ eps·|qᵀd|, cone violation ≤ eps (QP-006)
    int max_iterations = 200;          ///< Newton iterations (each: one factorization, two solves)
    int ruiz_iterations = 25;          ///< D ← D / √‖KKT column‖∞, equilibration passes
    double static_regularization = 1e-10;  ///< K + diag(ρ I, −ρ I) factored instead of K
    double dynamic_regularization = 1e-13;  ///< pivot d_k with sign s_k replaced by s_k·δ when s_k d_k < δ
    int max_refinement_steps = 8;      ///< v ← v + K̃⁻¹(b − K v) against the unregularized K
    double refinement_tolerance = 1e-13;  ///< stop refining when ‖b − Kv‖∞ ≤ tol·(1 + ‖b‖∞)
    double step_fraction = 0.995;      ///< α = min(1, fraction · max step to the boundary)
    bool verbose = false;              ///< one line per iteration to stderr

    /// False (with the reason in *why) for non-positive tolerances or counts, fraction ∉ (0, 1).
    bool Validate(std::string* why) const;
  };

  QpIpmSolver();
  explicit QpIpmSolver(Options options);
  ~QpIpmSolver();
  QpIpmSolver(const QpIpmSolver&) = delete;
  QpIpmSolver& operator=(const QpIpmSolver&) = delete;

  /// Analyses the pattern of P (upper triangle used) and A, scales, orders (AMD) and runs the
  /// symbolic factorization. Throws std::invalid_argument when the problem violates QP-001.
  void Setup(const QpProblem& problem);

  /// New values with the same sparsity pattern of P and A and the same sizes (bounds may change
  /// freely). Throws std::invalid_argument when the pattern differs or Setup was not called.
  void Update(const QpProblem& problem);

  /// Solves from the default starting point, or from (x, y, w) of `warm_start` when given.
  const QpSummary& Solve(const QpSolution* warm_start = nullptr);

  const QpSolution& solution() const { return solution_; }
  const QpSummary& summary() const { return summary_; }
  const Options& options() const { return options_; }

 private:
  Options options_;
  std::unique_ptr<internal::IpmWorkspace> work_;
  QpSolution solution_;
  QpSummary summary_;
};

}  // namespace polystance
