#pragma once
// Small infeasible / unbounded / feasible families shared by the QP tests (spec/qp.md QP-005,
// QP-006).
#include <limits>
#include <string>
#include <vector>

#include "polystance/qp/qp_problem.h"
#include "polystance/qp/qps_reader.h"
#include "qp_test_data.h"

namespace polystance::testing {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline QpSparseMatrix Sparse(int rows, int cols, std::vector<Eigen::Triplet<double>> entries) {
  QpSparseMatrix m(rows, cols);
  m.setFromTriplets(entries.begin(), entries.end());
  m.makeCompressed();
  return m;
}

// min ½‖x‖²  s.t.  x0 + x1 ≥ 2 + margin,  0 ≤ x ≤ 1: infeasible iff margin > 0.
inline QpProblem BoxCut(double margin) {
  QpProblem p;
  p.P = Sparse(2, 2, {{0, 0, 1.0}, {1, 1, 1.0}});
  p.q = Eigen::Vector2d(0.1, -0.2);
  p.A = Sparse(1, 2, {{0, 0, 1.0}, {0, 1, 1.0}});
  p.l = Eigen::VectorXd::Constant(1, 2.0 + margin);
  p.u = Eigen::VectorXd::Constant(1, kInf);
  p.lb = Eigen::Vector2d::Zero();
  p.ub = Eigen::Vector2d::Ones();
  return p;
}

// Contradicting rows: x0 − x1 ≤ 1 and x0 − x1 ≥ 1 + margin, plus an equality, x free.
inline QpProblem Rows(double margin) {
  QpProblem p;
  p.P = Sparse(3, 3, {{0, 0, 1.0}, {1, 1, 2.0}, {2, 2, 1.0}});
  p.q = Eigen::Vector3d(1.0, 0.0, -1.0);
  p.A = Sparse(3, 3, {{0, 0, 1.0}, {0, 1, -1.0}, {1, 0, 1.0}, {1, 1, -1.0}, {2, 0, 1.0}, {2, 2, 1.0}});
  p.l = Eigen::Vector3d(-kInf, 1.0 + margin, 0.5);
  p.u = Eigen::Vector3d(1.0, kInf, 0.5);
  p.lb = Eigen::Vector3d::Constant(-kInf);
  p.ub = Eigen::Vector3d::Constant(kInf);
  return p;
}

// min −x0 − x1 + ½x2²  s.t.  x0 − x1 ≤ 1, x0 ≥ 0, x1 ≥ 0: unbounded along d = (1, 1, 0).
inline QpProblem Ray(double slope) {
  QpProblem p;
  p.P = Sparse(3, 3, {{2, 2, 1.0}});
  p.q = Eigen::Vector3d(-1.0, -slope, 0.0);
  p.A = Sparse(1, 3, {{0, 0, 1.0}, {0, 1, -1.0}});
  p.l = Eigen::VectorXd::Constant(1, -kInf);
  p.u = Eigen::VectorXd::Constant(1, 1.0);
  p.lb = Eigen::Vector3d(0.0, 0.0, -kInf);
  p.ub = Eigen::Vector3d::Constant(kInf);
  return p;
}

// An MPC problem with one extra row contradicting row `row` by `margin` (a·x ≥ u_row + margin);
// row < 0 picks the first row with entries (rows 0 and 1 of LIPMWALK are empty).
inline QpProblem InfeasibleMpc(const std::string& name, int row, double margin) {
  QpProblem p = ReadQpsFile((QpDataDir() / "mpc" / (name + ".qps")).string());
  const int m = p.num_constraints();
  if (row < 0) {  // the first row with entries
    const QpSparseMatrix at = p.A.transpose();
    for (row = 0; row < m && at.col(row).nonZeros() == 0; ++row) {
    }
  }
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < p.A.outerSize(); ++j)
    for (QpSparseMatrix::InnerIterator it(p.A, j); it; ++it) {
      t.emplace_back(it.row(), it.col(), it.value());
      if (it.row() == row) t.emplace_back(m, it.col(), it.value());
    }
  p.A = Sparse(m + 1, p.num_variables(), t);
  p.l.conservativeResize(m + 1);
  p.u.conservativeResize(m + 1);
  p.l[m] = p.u[row] + margin;
  p.u[m] = kInf;
  p.row_names.clear();
  return p;
}

}  // namespace polystance::testing
