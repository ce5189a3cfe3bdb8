#pragma once
// Reduced quasi-definite KKT matrix K = [P + diag(hx), Aᵀ; A, −diag(hy)] with a fixed pattern:
// AMD ordering and LDL symbolic analysis once (SuiteSparse), numeric LDLᵀ per call with signed
// dynamic regularization, values written in place through index maps (spec/qp.md QP-007).
#include <vector>

#include "polystance/qp/qp_problem.h"

namespace polystance::internal {

class KktLdl {
 public:
  /// Builds the permuted upper-triangular pattern, the index maps, AMD order and the symbolic
  /// factorization. `p_upper` and `a` fix the pattern; their values are copied by SetMatrices.
  void Analyze(const QpSparseMatrix& p_upper, const QpSparseMatrix& a);
  /// Writes the off-diagonal values of P and A (same pattern as in Analyze).
  void SetMatrices(const QpSparseMatrix& p_upper, const QpSparseMatrix& a);
  /// Writes the diagonal: K_jj = P_jj + hx_j (j < n), K_{n+i,n+i} = −hy_i.
  void SetDiagonal(const double* hx, const double* hy);
  /// Numeric factorization. A pivot whose sign differs from the expected one (+ for x, − for y)
  /// or whose magnitude is below `delta` is replaced by ±delta. Returns the number of replaced
  /// pivots; *wrong_inertia counts those of the wrong sign (the inertia check).
  int Factor(double delta, int* wrong_inertia);
  /// Solves with the factor in place; b has the original (unpermuted) ordering.
  void Solve(double* b);

  int size() const { return size_; }
  long matrix_nonzeros() const { return static_cast<long>(ci_.size()); }
  long factor_nonzeros() const { return lp_.empty() ? 0 : lp_[size_]; }
  const std::vector<double>& p_diagonal() const { return p_diag_; }

 private:
  int n_ = 0, m_ = 0, size_ = 0;
  std::vector<int> cp_, ci_;
  std::vector<double> cx_;
  std::vector<int> perm_, pinv_, sign_;
  std::vector<int> p_map_, a_map_, diag_map_;
  std::vector<double> p_diag_;
  std::vector<int> lp_, parent_, lnz_, flag_, li_, pattern_;
  std::vector<double> lx_, d_, y_, work_;
};

}  // namespace polystance::internal
