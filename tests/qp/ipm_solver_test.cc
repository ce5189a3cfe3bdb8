// Problem contract, residual definitions and the interior point's API (spec/qp.md).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qp_residuals.h"

namespace polystance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QpSparseMatrix Sparse(int rows, int cols, std::initializer_list<Eigen::Triplet<double>> entries) {
  QpSparseMatrix m(rows, cols);
  m.setFromTriplets(entries.begin(), entries.end());
  m.makeCompressed();
  return m;
}

// min ½(x0² + x1²) − x0 − x1  s.t. x0 + x1 ≤ 1, 0 ≤ x ≤ 10: x* = (½, ½), y = ½, w = 0, f* = −¾.
QpProblem Simple() {
  QpProblem p;
  p.P = Sparse(2, 2, {{0, 0, 1.0}, {1, 1, 1.0}});
  p.q = Eigen::Vector2d(-1.0, -1.0);
  p.A = Sparse(1, 2, {{0, 0, 1.0}, {0, 1, 1.0}});
  p.l = Eigen::VectorXd::Constant(1, -kInf);
  p.u = Eigen::VectorXd::Constant(1, 1.0);
  p.lb = Eigen::Vector2d(0.0, 0.0);
  p.ub = Eigen::Vector2d(10.0, 10.0);
  return p;
}

std::string ErrorOf(const QpProblem& p) {
  try {
    ValidateQpProblem(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(QpProblem, QP_001_ContractViolationsNameTheArgument) {
  EXPECT_EQ(ErrorOf(Simple()), "");
  QpProblem p = Simple();
  p.q.resize(3);
  EXPECT_EQ(ErrorOf(p).rfind("P:", 0), 0u) << ErrorOf(p);
  p = Simple();
  p.l.resize(2);
  EXPECT_EQ(ErrorOf(p).rfind("l:", 0), 0u);
  p = Simple();
  p.q[0] = std::nan("");
  EXPECT_EQ(ErrorOf(p).rfind("q:", 0), 0u);
  p = Simple();
  p.A.coeffRef(0, 0) = kInf;
  EXPECT_EQ(ErrorOf(p).rfind("A:", 0), 0u);
  p = Simple();
  p.ub[1] = -kInf;
  EXPECT_EQ(ErrorOf(p).rfind("ub:", 0), 0u);
  p = Simple();
  p.P = Sparse(2, 2, {{0, 1, 1.0}, {1, 0, 2.0}});
  EXPECT_EQ(ErrorOf(p).rfind("P:", 0), 0u);
  QpIpmSolver solver;
  p = Simple();
  p.u.resize(0);
  EXPECT_THROW(solver.Setup(p), std::invalid_argument);
}

TEST(QpProblem, QP_001_EitherTriangleOfP) {
  QpProblem upper = Simple(), lower = Simple(), full = Simple();
  upper.P = Sparse(2, 2, {{0, 0, 2.0}, {0, 1, 0.5}, {1, 1, 1.0}});
  lower.P = Sparse(2, 2, {{0, 0, 2.0}, {1, 0, 0.5}, {1, 1, 1.0}});
  full.P = Sparse(2, 2, {{0, 0, 2.0}, {1, 0, 0.5}, {0, 1, 0.5}, {1, 1, 1.0}});
  const Eigen::Vector2d x(0.3, -0.7);
  for (const QpProblem* p : {&upper, &lower, &full}) {
    const QpSparseMatrix pu = UpperTriangleOfP(*p);
    EXPECT_DOUBLE_EQ(QpObjective(*p, pu, x), 0.5 * (2 * 0.09 + 2 * 0.5 * 0.3 * -0.7 + 0.49) - 0.3 + 0.7);
  }
  QpIpmSolver a, b;
  a.Setup(upper);
  b.Setup(lower);
  EXPECT_EQ(ToString(a.Solve().status), "solved");
  EXPECT_EQ(ToString(b.Solve().status), "solved");
  EXPECT_NEAR(a.summary().objective, b.summary().objective, 1e-9);
}

TEST(QpResiduals, QP_002_QP_003_DefinitionsOnAHandPoint) {
  const QpProblem p = Simple();
  const QpSparseMatrix pu = UpperTriangleOfP(p);
  // The optimum: stationarity x − 1 + y = 0 with y = ½ on the active upper side.
  QpResiduals r = ComputeQpResiduals(p, pu, Eigen::Vector2d(0.5, 0.5), Eigen::VectorXd::Constant(1, 0.5),
                                     Eigen::Vector2d::Zero());
  EXPECT_NEAR(r.primal, 0.0, 1e-15);
  EXPECT_NEAR(r.dual, 0.0, 1e-15);
  EXPECT_NEAR(r.gap, 0.0, 1e-15);
  EXPECT_NEAR(r.objective, -0.75, 1e-15);
  EXPECT_TRUE(r.sign_consistent);
  // A point violating the row by 0.5 and the bound by 1, with the wrong multiplier sign.
  r = ComputeQpResiduals(p, pu, Eigen::Vector2d(-1.0, 2.5), Eigen::VectorXd::Constant(1, -1.0),
                         Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(r.primal, 1.0);
  EXPECT_FALSE(r.sign_consistent);  // y < 0 pushes on l = −inf
  EXPECT_FALSE(r.Within(1e-3, 1e-3));
}

TEST(Ipm, QP_004_SolvesAndReportsFromUnscaledData) {
  const QpProblem p = Simple();
  QpIpmSolver solver;
  EXPECT_EQ(ToString(solver.summary().status), "not_run");
  solver.Setup(p);
  const QpSummary& s = solver.Solve();
  ASSERT_EQ(ToString(s.status), "solved") << s.FullReport();
  const QpSolution& x = solver.solution();
  EXPECT_NEAR(x.x[0], 0.5, 1e-7);
  EXPECT_NEAR(x.x[1], 0.5, 1e-7);
  EXPECT_NEAR(x.y[0], 0.5, 1e-7);
  EXPECT_NEAR(x.w.lpNorm<Eigen::Infinity>(), 0.0, 1e-7);
  const QpResiduals r = ComputeQpResiduals(p, UpperTriangleOfP(p), x.x, x.y, x.w);
  EXPECT_DOUBLE_EQ(r.primal, s.primal_residual);
  EXPECT_DOUBLE_EQ(r.dual, s.dual_residual);
  EXPECT_TRUE(r.Within(solver.options().eps_abs, solver.options().eps_rel));
  EXPECT_NE(s.BriefReport().find("solved"), std::string::npos);
  EXPECT_GT(s.kkt_size, 0);
  EXPECT_GE(s.factor_nonzeros, 0);
}

TEST(Ipm, QP_004_InvalidOptionsNeverRun) {
  QpIpmSolver::Options o;
  o.step_fraction = 1.5;
  std::string why;
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_NE(why.find("step_fraction"), std::string::npos);
  QpIpmSolver solver(o);
  solver.Setup(Simple());
  EXPECT_EQ(ToString(solver.Solve().status), "invalid_options");
  EXPECT_EQ(solver.summary().iterations, 0);
}

TEST(Ipm, QP_004_CrossedBoundsAreInvalidProblem) {
  QpProblem p = Simple();
  p.l[0] = 2.0;
  p.u[0] = 1.0;
  QpIpmSolver solver;
  solver.Setup(p);
  EXPECT_EQ(ToString(solver.Solve().status), "invalid_problem");
  EXPECT_NE(solver.summary().message.find("l[0]"), std::string::npos);
}

TEST(Ipm, QP_004_NeverSolvedOutsideTolerance) {
  // With one iteration allowed the point cannot meet 1e-9: the status must say so.
  QpIpmSolver::Options o;
  o.max_iterations = 1;
  QpIpmSolver solver(o);
  solver.Setup(Simple());
  const QpSummary& s = solver.Solve();
  const QpSolution& x = solver.solution();
  const QpResiduals r = ComputeQpResiduals(Simple(), UpperTriangleOfP(Simple()), x.x, x.y, x.w);
  if (s.status == QpStatus::kSolved) EXPECT_TRUE(r.Within(o.eps_abs, o.eps_rel));
  else EXPECT_FALSE(r.Within(o.eps_abs, o.eps_rel));
}

TEST(Ipm, QP_007_UpdateKeepsPatternAndRejectsOthers) {
  QpProblem p = Simple();
  QpIpmSolver solver;
  solver.Setup(p);
  ASSERT_EQ(ToString(solver.Solve().status), "solved");
  const long fill = solver.summary().factor_nonzeros;
  // New values, same pattern: q = (−2, 0), u = 3: x* = (2, 0) with x1 at its bound, w1 = 1.
  p.q = Eigen::Vector2d(-2.0, 1.0);
  p.u[0] = 3.0;
  solver.Update(p);
  ASSERT_EQ(ToString(solver.Solve().status), "solved");
  EXPECT_EQ(solver.summary().factor_nonzeros, fill);
  EXPECT_NEAR(solver.solution().x[0], 2.0, 1e-7);
  EXPECT_NEAR(solver.solution().x[1], 0.0, 1e-7);
  EXPECT_NEAR(solver.solution().w[1], -1.0, 1e-7);  // lower bound active: w < 0
  // Warm start from the solution converges too.
  const QpSolution warm = solver.solution();
  EXPECT_EQ(ToString(solver.Solve(&warm).status), "solved");
  QpProblem other = p;
  other.A = Sparse(1, 2, {{0, 0, 1.0}});
  EXPECT_THROW(solver.Update(other), std::invalid_argument);
  QpIpmSolver fresh;
  EXPECT_THROW(fresh.Update(p), std::invalid_argument);
}

TEST(Ipm, QP_007_EqualityOnlyAndDependentRows) {
  // Duplicated equality row: K without regularization is singular; regularization + refinement
  // must still give the solution x = (½, ½) of min ½‖x‖² s.t. x0 + x1 = 1 (twice).
  QpProblem p;
  p.P = Sparse(2, 2, {{0, 0, 1.0}, {1, 1, 1.0}});
  p.q = Eigen::Vector2d::Zero();
  p.A = Sparse(2, 2, {{0, 0, 1.0}, {0, 1, 1.0}, {1, 0, 1.0}, {1, 1, 1.0}});
  p.l = p.u = Eigen::Vector2d(1.0, 1.0);
  p.lb = Eigen::Vector2d::Constant(-kInf);
  p.ub = Eigen::Vector2d::Constant(kInf);
  QpIpmSolver solver;
  solver.Setup(p);
  ASSERT_EQ(ToString(solver.Solve().status), "solved") << solver.summary().FullReport();
  EXPECT_NEAR(solver.solution().x[0], 0.5, 1e-8);
  EXPECT_NEAR(solver.solution().y.sum(), -0.5, 1e-8);
}

}  // namespace
}  // namespace polystance
