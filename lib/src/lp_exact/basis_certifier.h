#pragma once
/// \file BasisCertifier (LPX-017): is a floating solve's basis exactly optimal? The check of the
/// certified path without the simplex around it: one fraction-free factorization (LPX-016), x_B
/// kept as integers and compared with its bounds by integer products, y by the transposed solve
/// and the reduced costs' signs (LPX-001's double filter first). Only the values asked for are
/// formed as rationals, so a certification costs one gcd per wanted value instead of one per
/// basic variable. Private to the exact modules.

#include <CGAL/Gmpq.h>
#include <Eigen/Core>

#include <vector>

#include "lp_exact/fraction_free_lu.h"
#include "polystance/lp/lp_problem.h"

namespace polystance {
namespace internal {

class BasisCertifier {
 public:
  using Q = CGAL::Gmpq;
  using Index = Eigen::Index;
  using QVector = Eigen::Matrix<Q, Eigen::Dynamic, 1>;

  /// The LP min cᵀx, Ax = b, l ≤ x ≤ u (the objective from SetObjective, initially problem.c).
  /// Throws std::invalid_argument per LpProblem::CheckContract.
  explicit BasisCertifier(const LpProblem<Q>& problem);
  const LpProblem<Q>& problem() const { return problem_; }
  /// Throws std::invalid_argument (`c`) on a size mismatch.
  void SetObjective(const QVector& c);
  /// True when `basis` (n structural and m artificial statuses, as Simplex reports them) is an
  /// exactly optimal basis of the LP: m basic variables, a nonsingular B, every nonbasic
  /// structural at a finite bound it names (a nonbasic free variable is not certified), the
  /// artificials basic at 0 or nonbasic, x_B = B⁻¹(b − N x_N) within its bounds, and
  /// d_j = c_j − A_jᵀy with y = B⁻ᵀc_B of the optimal sign at every nonbasic structural that is not
  /// fixed (≥ 0 at a lower bound, ≤ 0 at an upper one). False otherwise (not a verdict on the LP).
  /// Throws std::invalid_argument (`basis`) when the status vectors have the wrong sizes.
  bool Certify(const LpBasis& basis);
  /// x_j of the last basis certified (Certify returned true).
  Q Value(Index j);

 private:
  LpProblem<Q> problem_;
  std::vector<Index> col_start_, row_index_;  // A compressed by column (nonzeros)
  std::vector<Q> value_;
  FractionFreeLu lu_;
  std::vector<Index> basic_;     // basis position → column (n + i: artificial i)
  std::vector<Index> position_;  // column → basis position, or −1
  std::vector<VariableStatus> status_;
  FractionFreeLu::QMatrix b_;
  QVector rhs_, cost_b_;
};

}  // namespace internal
}  // namespace polystance
