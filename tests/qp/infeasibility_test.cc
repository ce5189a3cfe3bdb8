// Infeasible and unbounded families; certificates re-checked from the data (spec/qp.md QP-005,
// QP-006).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qp_residuals.h"
#include "polystance/qp/qps_reader.h"
#include "qp_test_data.h"

namespace polystance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QpSparseMatrix Sparse(int rows, int cols, std::vector<Eigen::Triplet<double>> entries) {
  QpSparseMatrix m(rows, cols);
  m.setFromTriplets(entries.begin(), entries.end());
  m.makeCompressed();
  return m;
}

// min ½‖x‖²  s.t.  x0 + x1 ≥ 2 + margin,  0 ≤ x ≤ 1: infeasible iff margin > 0.
QpProblem BoxCut(double margin) {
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
QpProblem Rows(double margin) {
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
QpProblem Ray(double slope) {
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

// An MPC problem with one extra row contradicting row `row` by `margin` (a·x ≥ u_row + margin).
QpProblem InfeasibleMpc(const std::string& name, int row, double margin) {
  QpProblem p = ReadQpsFile((testing::QpDataDir() / "mpc" / (name + ".qps")).string());
  const int m = p.num_constraints();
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

QpStatus SolveIpm(const QpProblem& p, QpSolution* solution) {
  QpIpmSolver solver;
  solver.Setup(p);
  const QpStatus status = solver.Solve().status;
  *solution = solver.solution();
  return status;
}

void ExpectPrimalInfeasible(const QpProblem& p) {
  QpSolution s;
  const QpStatus status = SolveIpm(p, &s);
  ASSERT_EQ(ToString(status), "primal_infeasible");
  EXPECT_TRUE(CheckPrimalInfeasibilityCertificate(p, s.certificate_y, s.certificate_w, 1e-6));
  // Independently: σ(y, w) < 0 and ‖Aᵀy + w‖ small against it.
  const double sigma = SupportFunction(p.l, p.u, s.certificate_y) + SupportFunction(p.lb, p.ub, s.certificate_w);
  EXPECT_LT(sigma, 0.0);
  EXPECT_LE((p.A.transpose() * s.certificate_y + s.certificate_w).lpNorm<Eigen::Infinity>(), 1e-6 * -sigma);
}

void ExpectSolved(const QpProblem& p) {
  QpSolution s;
  ASSERT_EQ(ToString(SolveIpm(p, &s)), "solved");
  const QpResiduals r = ComputeQpResiduals(p, UpperTriangleOfP(p), s.x, s.y, s.w);
  EXPECT_TRUE(r.Within(1e-8, 1e-8));
}

TEST(Infeasibility, QP_005_BoxCutFamily) {
  for (double margin : {1.0, 1e-1, 1e-2, 1e-3, 1e-5, 1e-6}) {
    SCOPED_TRACE(margin);
    ExpectPrimalInfeasible(BoxCut(margin));
  }
  for (double margin : {-1e-6, -1e-3, -1e-1}) ExpectSolved(BoxCut(margin));
}

TEST(Infeasibility, QP_005_ContradictingRowsFamily) {
  for (double margin : {10.0, 1.0, 1e-2, 1e-3, 1e-5, 1e-6}) {
    SCOPED_TRACE(margin);
    ExpectPrimalInfeasible(Rows(margin));
  }
  ExpectSolved(Rows(0.0));  // x0 − x1 = 1 exactly: feasible, degenerate
}

TEST(Infeasibility, QP_005_InfeasibleMpcVariants) {
  for (const std::string name : {"LIPMWALK0", "LIPMWALK7", "WHLIPBAL3"}) {
    for (double margin : {1e-1, 1e-3, 1e-5, 1e-6}) {
      SCOPED_TRACE(name + " " + std::to_string(margin));
      ExpectPrimalInfeasible(InfeasibleMpc(name, 1, margin));
    }
  }
}

TEST(Infeasibility, QP_005_CertificateCheckRejectsNonCertificates) {
  const QpProblem p = BoxCut(1.0);
  // y = −1 on the row (lower active), w = (1, 1) on the upper bounds: Aᵀy + w = 0, σ = −3 + 2.
  EXPECT_TRUE(CheckPrimalInfeasibilityCertificate(p, Eigen::VectorXd::Constant(1, -1.0), Eigen::Vector2d(1, 1), 1e-9));
  // Wrong sign on the row (pushes on u = +inf) or zero vectors are rejected.
  EXPECT_FALSE(CheckPrimalInfeasibilityCertificate(p, Eigen::VectorXd::Constant(1, 1.0), Eigen::Vector2d(-1, -1), 1e-9));
  EXPECT_FALSE(CheckPrimalInfeasibilityCertificate(p, Eigen::VectorXd::Zero(1), Eigen::Vector2d::Zero(), 1e-9));
  // On the feasible member the same vector has σ = −2 + 2 = 0: not a certificate.
  EXPECT_FALSE(CheckPrimalInfeasibilityCertificate(BoxCut(0.0), Eigen::VectorXd::Constant(1, -1.0),
                                                   Eigen::Vector2d(1, 1), 1e-9));
}

TEST(Unboundedness, QP_006_RayFamily) {
  for (double slope : {1.0, 1e-2, -0.5}) {
    SCOPED_TRACE(slope);
    const QpProblem p = Ray(slope);
    QpSolution s;
    ASSERT_EQ(ToString(SolveIpm(p, &s)), "dual_infeasible");
    const QpSparseMatrix pu = UpperTriangleOfP(p);
    EXPECT_TRUE(CheckDualInfeasibilityCertificate(p, pu, s.certificate_x, 1e-6));
    const Eigen::VectorXd d = s.certificate_x / s.certificate_x.lpNorm<Eigen::Infinity>();
    EXPECT_LT(p.q.dot(d), 0.0);
    EXPECT_LE(SymmetricProduct(pu, d).lpNorm<Eigen::Infinity>(), 1e-6);
    EXPECT_LE((p.A * d)[0], 1e-6);
    EXPECT_GE(d.head(2).minCoeff(), -1e-6);
  }
}

TEST(Unboundedness, QP_006_BoundedMemberIsSolved) {
  // With x1 ≤ 5 the ray is cut: the optimum is x = (6, 5, 0) for slope 1.
  QpProblem p = Ray(1.0);
  p.ub[1] = 5.0;
  QpSolution s;
  ASSERT_EQ(ToString(SolveIpm(p, &s)), "solved");
  EXPECT_NEAR(s.x[0], 6.0, 1e-6);
  EXPECT_NEAR(s.x[1], 5.0, 1e-6);
  const QpSparseMatrix pu = UpperTriangleOfP(p);
  EXPECT_FALSE(CheckDualInfeasibilityCertificate(p, pu, Eigen::Vector3d(1, 1, 0), 1e-9));
}

}  // namespace
}  // namespace polystance
