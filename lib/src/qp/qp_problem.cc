#include "polystance/qp/qp_problem.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "polystance/qp/qp_solution.h"
#include "polystance/qp/qp_status.h"

namespace polystance {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

bool AllFinite(const QpSparseMatrix& m) {
  for (int k = 0; k < m.outerSize(); ++k)
    for (QpSparseMatrix::InnerIterator it(m, k); it; ++it)
      if (!std::isfinite(it.value())) return false;
  return true;
}

}  // namespace

std::string ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kSolved: return "solved";
    case QpStatus::kSolvedInaccurate: return "solved_inaccurate";
    case QpStatus::kPrimalInfeasible: return "primal_infeasible";
    case QpStatus::kDualInfeasible: return "dual_infeasible";
    case QpStatus::kMaxIterations: return "max_iterations";
    case QpStatus::kNumericalFailure: return "numerical_failure";
    case QpStatus::kInvalidProblem: return "invalid_problem";
    case QpStatus::kInvalidOptions: return "invalid_options";
    case QpStatus::kNotRun: return "not_run";
  }
  return "unknown";
}

std::string QpSummary::BriefReport() const {
  std::ostringstream out;
  out << backend << ": " << ToString(status) << " in " << iterations << " iterations, objective " << objective
      << ", primal " << primal_residual << ", dual " << dual_residual << ", gap " << duality_gap;
  if (!message.empty()) out << " (" << message << ")";
  return out.str();
}

std::string QpSummary::FullReport() const {
  std::ostringstream out;
  out << "backend            " << backend << "\n"
      << "status             " << ToString(status) << "\n"
      << "message            " << message << "\n"
      << "objective          " << objective << "\n"
      << "primal residual    " << primal_residual << "\n"
      << "dual residual      " << dual_residual << "\n"
      << "duality gap        " << duality_gap << "\n"
      << "iterations         " << iterations << "\n"
      << "factorizations     " << factorizations << "\n"
      << "regularized pivots " << regularized_pivots << "\n"
      << "KKT size           " << kkt_size << "\n"
      << "KKT nonzeros       " << kkt_nonzeros << "\n"
      << "factor nonzeros    " << factor_nonzeros << "\n"
      << "setup time (ms)    " << setup_time_ms << "\n"
      << "solve time (ms)    " << solve_time_ms << "\n";
  return out.str();
}

void ValidateQpProblem(const QpProblem& p) {
  const long n = p.q.size();
  const long m = p.A.rows();
  Require(p.P.rows() == n && p.P.cols() == n, "P: must be n×n with n = size of q");
  Require(p.A.cols() == n, "A: must have n = size of q columns");
  Require(p.l.size() == m, "l: must have one entry per row of A");
  Require(p.u.size() == m, "u: must have one entry per row of A");
  Require(p.lb.size() == n, "lb: must have one entry per variable");
  Require(p.ub.size() == n, "ub: must have one entry per variable");
  Require(p.q.allFinite(), "q: entries must be finite");
  Require(std::isfinite(p.r), "r: must be finite");
  Require(AllFinite(p.P), "P: entries must be finite");
  Require(AllFinite(p.A), "A: entries must be finite");
  for (long i = 0; i < m; ++i) {
    Require(!std::isnan(p.l[i]) && p.l[i] != INFINITY, "l: entry " + std::to_string(i) + " is NaN or +inf");
    Require(!std::isnan(p.u[i]) && p.u[i] != -INFINITY, "u: entry " + std::to_string(i) + " is NaN or -inf");
  }
  for (long j = 0; j < n; ++j) {
    Require(!std::isnan(p.lb[j]) && p.lb[j] != INFINITY, "lb: entry " + std::to_string(j) + " is NaN or +inf");
    Require(!std::isnan(p.ub[j]) && p.ub[j] != -INFINITY, "ub: entry " + std::to_string(j) + " is NaN or -inf");
  }
  Require(p.row_names.empty() || static_cast<long>(p.row_names.size()) == m, "row_names: empty or one per row");
  Require(p.column_names.empty() || static_cast<long>(p.column_names.size()) == n,
          "column_names: empty or one per variable");
  bool lower = false, upper = false;
  for (int k = 0; k < p.P.outerSize(); ++k)
    for (QpSparseMatrix::InnerIterator it(p.P, k); it; ++it) {
      if (it.row() > it.col()) lower = true;
      if (it.row() < it.col()) upper = true;
    }
  if (lower && upper) {
    const QpSparseMatrix t = p.P.transpose();
    Require((QpSparseMatrix(p.P - t)).norm() <= 1e-12 * (1.0 + p.P.norm()),
            "P: entries in both triangles but not symmetric");
  }
}

QpSparseMatrix UpperTriangleOfP(const QpProblem& p) {
  bool upper = false;
  for (int k = 0; k < p.P.outerSize(); ++k)
    for (QpSparseMatrix::InnerIterator it(p.P, k); it; ++it)
      if (it.row() < it.col()) upper = true;
  QpSparseMatrix result;
  if (upper) {
    result = p.P.triangularView<Eigen::Upper>();
  } else {
    result = QpSparseMatrix(p.P.transpose()).triangularView<Eigen::Upper>();
  }
  result.makeCompressed();
  return result;
}

Eigen::VectorXd SymmetricProduct(const QpSparseMatrix& p_upper, const Eigen::VectorXd& x) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(x.size());
  for (int j = 0; j < p_upper.outerSize(); ++j)
    for (QpSparseMatrix::InnerIterator it(p_upper, j); it; ++it) {
      const int i = it.row();
      y[i] += it.value() * x[j];
      if (i != j) y[j] += it.value() * x[i];
    }
  return y;
}

double QpObjective(const QpProblem& p, const QpSparseMatrix& p_upper, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(SymmetricProduct(p_upper, x)) + p.q.dot(x) + p.r;
}

std::string CrossedBounds(const QpProblem& p) {
  std::ostringstream out;
  out.precision(17);
  for (long i = 0; i < p.l.size(); ++i)
    if (p.l[i] > p.u[i]) {
      out << "l[" << i << "] = " << p.l[i] << " > u[" << i << "] = " << p.u[i];
      return out.str();
    }
  for (long j = 0; j < p.lb.size(); ++j)
    if (p.lb[j] > p.ub[j]) {
      out << "lb[" << j << "] = " << p.lb[j] << " > ub[" << j << "] = " << p.ub[j];
      return out.str();
    }
  return {};
}

}  // namespace polystance
