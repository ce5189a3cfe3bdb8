#pragma once
/// \file Primal–dual point, infeasibility certificates and the solve summary (both backends).

#include <limits>
#include <string>

#include <Eigen/Core>

#include "polystance/qp/qp_status.h"

namespace polystance {

/// Sign convention (spec/qp.md QP-002): stationarity Px + q + Aᵀy + w = 0, with y_i > 0 only
/// where the upper bound u_i is active and y_i < 0 only where l_i is active (likewise w for
/// the variable bounds).
struct QpSolution {
  Eigen::VectorXd x;  ///< primal point (n)
  Eigen::VectorXd y;  ///< constraint multipliers (m)
  Eigen::VectorXd w;  ///< bound multipliers (n)
  /// kPrimalInfeasible: Farkas vector (y, w) with Aᵀy + w ≈ 0 and σ(y, w) < 0 (QP-005).
  Eigen::VectorXd certificate_y;
  Eigen::VectorXd certificate_w;
  /// kDualInfeasible: ray d with Pd ≈ 0, qᵀd < 0, Ad and d in the recession cones (QP-006).
  Eigen::VectorXd certificate_x;
};

/// Status, residuals recomputed from the unscaled data, counts and timings.
struct QpSummary {
  QpStatus status = QpStatus::kNotRun;
  std::string message = "Solve was not called.";
  std::string backend;
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< ½xᵀPx + qᵀx + r
  double primal_residual = std::numeric_limits<double>::infinity();  ///< QP-003 r_p
  double dual_residual = std::numeric_limits<double>::infinity();    ///< QP-003 r_d
  double duality_gap = std::numeric_limits<double>::infinity();      ///< QP-003 gap
  int iterations = 0;
  int factorizations = 0;
  int regularized_pivots = 0;  ///< pivots raised by dynamic regularization (all iterations)
  int kkt_size = 0;            ///< dimension of the factored matrix
  long kkt_nonzeros = 0;       ///< nonzeros of its upper triangle
  long factor_nonzeros = 0;    ///< nonzeros of the factor L (fill)
  double setup_time_ms = 0.0;  ///< scaling, ordering, symbolic analysis
  double solve_time_ms = 0.0;  ///< iterations incl. numeric factorizations

  /// One line: `solved in 12 iterations, objective …, residuals …`.
  std::string BriefReport() const;
  /// Several lines with every field.
  std::string FullReport() const;
};

}  // namespace polystance
