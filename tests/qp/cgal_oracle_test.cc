// CGAL's exact QP solver (Gmpzf arithmetic) as the oracle on small random problems (spec/qp.md
// QP-012): statuses must match and objectives agree. The only CGAL translation unit of the QP tests.
#include <random>

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <gtest/gtest.h>

#include "polystance/qp/active_set_solver.h"
#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qp_residuals.h"
#include "polystance/testing/qp_generators.h"
#include "qp_families.h"

namespace polystance {
namespace {

enum class Exact { kOptimal, kInfeasible, kUnbounded };

struct ExactResult {
  Exact status;
  double objective = 0.0;
};

// ½xᵀPx + qᵀx + r  →  CGAL's xᵀDx + cᵀx + c0 with 2D = P (lower triangle given to set_d).
ExactResult SolveExactly(const QpProblem& p) {
  CGAL::Quadratic_program<double> qp(CGAL::SMALLER, false, 0.0, false, 0.0);
  const QpSparseMatrix pu = UpperTriangleOfP(p);
  for (int j = 0; j < pu.outerSize(); ++j)
    for (QpSparseMatrix::InnerIterator it(pu, j); it; ++it) qp.set_d(j, static_cast<int>(it.row()), it.value());
  for (int j = 0; j < p.num_variables(); ++j) {
    qp.set_c(j, p.q[j]);
    qp.set_l(j, std::isfinite(p.lb[j]), std::isfinite(p.lb[j]) ? p.lb[j] : 0.0);
    qp.set_u(j, std::isfinite(p.ub[j]), std::isfinite(p.ub[j]) ? p.ub[j] : 0.0);
  }
  qp.set_c0(p.r);
  int row = 0;
  auto add_row = [&](int i, CGAL::Comparison_result rel, double b) {
    for (int j = 0; j < p.A.outerSize(); ++j)
      for (QpSparseMatrix::InnerIterator it(p.A, j); it; ++it)
        if (it.row() == i) qp.set_a(j, row, it.value());
    qp.set_r(row, rel);
    qp.set_b(row, b);
    ++row;
  };
  for (int i = 0; i < p.num_constraints(); ++i) {
    if (p.l[i] == p.u[i]) {
      add_row(i, CGAL::EQUAL, p.l[i]);
      continue;
    }
    if (std::isfinite(p.l[i])) add_row(i, CGAL::LARGER, p.l[i]);
    if (std::isfinite(p.u[i])) add_row(i, CGAL::SMALLER, p.u[i]);
  }
  const auto s = CGAL::solve_quadratic_program(qp, CGAL::Gmpzf());
  if (s.is_infeasible()) return {Exact::kInfeasible};
  if (s.is_unbounded()) return {Exact::kUnbounded};
  return {Exact::kOptimal, CGAL::to_double(s.objective_value())};
}

// Random small problem, status unknown in advance: PSD P of rank ≤ n − 1 (when `singular`),
// random rows and bounds that may be inconsistent or leave a direction free.
QpProblem RandomProblem(std::uint32_t seed, bool singular) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), coin(0.0, 1.0);
  const int n = 2 + static_cast<int>(rng() % 4);
  const int m = 1 + static_cast<int>(rng() % 5);
  Eigen::MatrixXd M(singular ? n - 1 : n, n);
  for (int i = 0; i < M.rows(); ++i)
    for (int j = 0; j < n; ++j) M(i, j) = std::round(4 * unit(rng)) / 4;  // dyadic: exact in both
  // Every fourth problem leaves x0 out of P and of the rows, free: unbounded iff q0 ≠ 0 and the
  // rest is feasible.
  const bool free_x0 = seed % 4 == 0;
  if (free_x0) M.col(0).setZero();
  Eigen::MatrixXd P = M.transpose() * M;
  if (!singular) P += Eigen::MatrixXd::Identity(n, n);
  QpProblem p;
  p.P = QpSparseMatrix(Eigen::MatrixXd(P.triangularView<Eigen::Upper>()).sparseView());
  p.q = Eigen::VectorXd(n);
  for (int j = 0; j < n; ++j) p.q[j] = std::round(8 * unit(rng)) / 4;
  Eigen::MatrixXd A(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = coin(rng) < 0.6 ? std::round(4 * unit(rng)) / 4 : 0.0;
  if (free_x0) A.col(0).setZero();
  p.A = A.sparseView();
  p.l.resize(m);
  p.u.resize(m);
  for (int i = 0; i < m; ++i) {
    const double a = std::round(8 * unit(rng)) / 4, b = std::round(8 * unit(rng)) / 4;
    const double kind = coin(rng);
    if (kind < 0.2) p.l[i] = p.u[i] = a;
    else if (kind < 0.5) { p.l[i] = -INFINITY; p.u[i] = a; }
    else if (kind < 0.8) { p.l[i] = a; p.u[i] = INFINITY; }
    else { p.l[i] = std::min(a, b); p.u[i] = std::max(a, b) + 0.25; }
  }
  p.lb.resize(n);
  p.ub.resize(n);
  for (int j = 0; j < n; ++j) {
    p.lb[j] = coin(rng) < 0.6 ? -1.0 - std::round(4 * coin(rng)) / 4 : -INFINITY;
    p.ub[j] = coin(rng) < 0.6 ? 1.0 + std::round(4 * coin(rng)) / 4 : INFINITY;
  }
  if (free_x0) {
    p.lb[0] = -INFINITY;
    p.ub[0] = INFINITY;
  }
  return p;
}

const char* Name(Exact e) {
  return e == Exact::kOptimal ? "solved" : e == Exact::kInfeasible ? "primal_infeasible" : "dual_infeasible";
}

TEST(CgalOracle, QP_012_RandomProblemsMatchTheExactSolver) {
  int counts[3] = {0, 0, 0};
  for (std::uint32_t seed = 1; seed <= 400; ++seed) {
    const bool singular = seed % 2 == 0;
    const QpProblem p = RandomProblem(seed, singular);
    const ExactResult exact = SolveExactly(p);
    ++counts[static_cast<int>(exact.status)];
    SCOPED_TRACE("seed " + std::to_string(seed));
    QpIpmSolver ipm;
    ipm.Setup(p);
    const QpSummary& s = ipm.Solve();
    EXPECT_EQ(ToString(s.status), Name(exact.status)) << s.BriefReport();
    if (exact.status == Exact::kOptimal && s.status == QpStatus::kSolved) {
      EXPECT_NEAR(s.objective, exact.objective, 1e-6 * std::max(1.0, std::abs(exact.objective)));
    }
    if (!singular) {  // the dense backend needs P positive definite
      QpActiveSetSolver as;
      const QpSummary& a = as.Solve(p);
      EXPECT_EQ(ToString(a.status), Name(exact.status)) << a.BriefReport();
      if (exact.status == Exact::kOptimal && a.status == QpStatus::kSolved) {
        EXPECT_NEAR(a.objective, exact.objective, 1e-6 * std::max(1.0, std::abs(exact.objective)));
      }
    }
  }
  // The family exercises every outcome.
  EXPECT_GT(counts[0], 20);
  EXPECT_GT(counts[1], 5);
  EXPECT_GT(counts[2], 2);
}

TEST(CgalOracle, QP_012_KnownSolutionAndFamiliesMatch) {
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    testing::KnownSolutionOptions o;
    o.num_variables = 5;
    o.num_inequalities = 6;
    o.num_equalities = 1;
    const testing::KnownSolutionQp k = testing::MakeKnownSolutionQp(o, seed);
    const ExactResult exact = SolveExactly(k.problem);
    ASSERT_EQ(exact.status, Exact::kOptimal);
    const double f = QpObjective(k.problem, UpperTriangleOfP(k.problem), k.x);
    EXPECT_NEAR(exact.objective, f, 1e-9 * std::max(1.0, std::abs(f)));
  }
  EXPECT_EQ(SolveExactly(testing::BoxCut(1e-6)).status, Exact::kInfeasible);
  EXPECT_EQ(SolveExactly(testing::BoxCut(0.0)).status, Exact::kOptimal);
  EXPECT_EQ(SolveExactly(testing::Ray(1.0)).status, Exact::kUnbounded);
}

}  // namespace
}  // namespace polystance
