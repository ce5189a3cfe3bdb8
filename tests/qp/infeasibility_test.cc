// Infeasible and unbounded families; certificates re-checked from the data (spec/qp.md QP-005,
// QP-006).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qp_residuals.h"
#include "polystance/qp/qps_reader.h"
#include "qp_families.h"

namespace polystance {
namespace {

using testing::BoxCut;
using testing::InfeasibleMpc;
using testing::Ray;
using testing::Rows;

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
      ExpectPrimalInfeasible(InfeasibleMpc(name, -1, margin));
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
