#pragma once
/// \file Optimality residuals and certificate checks recomputed from the problem data (QP-003,
/// QP-005, QP-006). Both solvers call these before reporting; tests call them independently.

#include <Eigen/Core>

#include "polystance/qp/qp_problem.h"

namespace polystance {

/// Residuals of a primal–dual point in the units of the data (spec/qp.md QP-003).
struct QpResiduals {
  double primal = 0.0;  ///< ‖Ax − Π_[l,u](Ax)‖∞ ∨ ‖x − Π_[lb,ub](x)‖∞
  double dual = 0.0;    ///< ‖Px + q + Aᵀy + w‖∞
  double gap = 0.0;     ///< |xᵀPx + qᵀx + σ_[l,u](y) + σ_[lb,ub](w)|
  double primal_scale = 0.0;  ///< max(‖Ax‖∞, ‖x‖∞)
  double dual_scale = 0.0;    ///< max(‖Px‖∞, ‖q‖∞, ‖Aᵀy‖∞, ‖w‖∞)
  double gap_scale = 0.0;     ///< max(|xᵀPx|, |qᵀx|, |σ(y)|, |σ(w)|)
  bool sign_consistent = true;  ///< y, w have no component pushing on a missing bound
  double objective = 0.0;

  /// r ≤ eps_abs + eps_rel·scale for all three and sign_consistent.
  bool Within(double eps_abs, double eps_rel) const;
};

/// Computes QpResiduals; `p_upper` is UpperTriangleOfP(problem).
QpResiduals ComputeQpResiduals(const QpProblem& problem, const QpSparseMatrix& p_upper,
                               const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                               const Eigen::VectorXd& w);

/// Primal infeasibility (QP-005): signs consistent with the finite bounds, σ(y, w) <
/// −tolerance·‖(y, w)‖∞, and ‖Aᵀy + w‖∞ ≤ tolerance·|σ(y, w)| (so no x with ‖x‖₁ ≤ 1/tolerance
/// is feasible).
bool CheckPrimalInfeasibilityCertificate(const QpProblem& problem, const Eigen::VectorXd& y,
                                         const Eigen::VectorXd& w, double tolerance);

/// Dual infeasibility (QP-006): with d scaled to ‖d‖∞ = 1, qᵀd < −tolerance·max(1, ‖q‖∞),
/// ‖Pd‖∞ ≤ tolerance·|qᵀd|, and Ad, d in the recession cones of [l,u], [lb,ub] up to
/// tolerance·max(1, ‖A‖∞).
bool CheckDualInfeasibilityCertificate(const QpProblem& problem, const QpSparseMatrix& p_upper,
                                       const Eigen::VectorXd& d, double tolerance);

/// σ_[l,u](y) = Σ u_i max(y_i, 0) − l_i max(−y_i, 0), the support function (+inf when a
/// component pushes on an infinite bound).
double SupportFunction(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const Eigen::VectorXd& y);

}  // namespace polystance
