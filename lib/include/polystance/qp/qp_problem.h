#pragma once
/// \file The convex QP: minimize ½xᵀPx + qᵀx + r  s.t.  l ≤ Ax ≤ u,  lb ≤ x ≤ ub.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace polystance {

/// Compressed sparse column matrix (Eigen's default storage is column-major CSC).
using QpSparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// A convex quadratic program in the form of spec/qp.md QP-001.
///
/// P is symmetric positive semidefinite and given by its upper triangle, its lower triangle, or
/// both (then it must be symmetric). Equalities are rows with l_i = u_i; ±infinity marks a missing
/// bound. Names are optional metadata (the QPS reader fills them).
struct QpProblem {
  std::string name;
  QpSparseMatrix P;     ///< n×n, one triangle or both
  Eigen::VectorXd q;    ///< n
  double r = 0.0;       ///< objective constant
  QpSparseMatrix A;     ///< m×n
  Eigen::VectorXd l;    ///< m, may hold -inf
  Eigen::VectorXd u;    ///< m, may hold +inf
  Eigen::VectorXd lb;   ///< n, may hold -inf
  Eigen::VectorXd ub;   ///< n, may hold +inf
  std::vector<std::string> row_names;     ///< empty or m names
  std::vector<std::string> column_names;  ///< empty or n names

  int num_variables() const { return static_cast<int>(q.size()); }
  int num_constraints() const { return static_cast<int>(A.rows()); }
};

/// Checks the contract of QP-001 (sizes, finite P, q, r, A; no NaN bounds; l ≠ +inf, u ≠ -inf;
/// P one triangle or symmetric). Throws std::invalid_argument naming the offending argument.
/// Crossed bounds (l_i > u_i) are not a contract violation: solvers report kInvalidProblem.
void ValidateQpProblem(const QpProblem& problem);

/// The upper triangle of P (from whichever triangle was given), compressed, n×n.
QpSparseMatrix UpperTriangleOfP(const QpProblem& problem);

/// ½xᵀPx + qᵀx + r with P read from `p_upper` (an upper triangle).
double QpObjective(const QpProblem& problem, const QpSparseMatrix& p_upper, const Eigen::VectorXd& x);

/// Product P·x from an upper triangle (the full symmetric product).
Eigen::VectorXd SymmetricProduct(const QpSparseMatrix& p_upper, const Eigen::VectorXd& x);

/// Returns an empty string when bounds are consistent (l ≤ u, lb ≤ ub), else a message naming the
/// first crossed pair (`l[3] = 2 > u[3] = 1`).
std::string CrossedBounds(const QpProblem& problem);

}  // namespace polystance
