// The same suites on both backends (spec/qp.md QP-010, QP-011): known-solution problems,
// infeasible families, and the test-set problems the dense backend accepts.
#include <cmath>
#include <functional>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "polystance/qp/active_set_solver.h"
#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qp_residuals.h"
#include "polystance/qp/qps_reader.h"
#include "polystance/testing/qp_generators.h"
#include "qp_families.h"

namespace polystance {
namespace {

enum class Backend { kIpm, kActiveSet };

struct Outcome {
  QpSummary summary;
  QpSolution solution;
};

Outcome SolveWith(Backend backend, const QpProblem& p) {
  Outcome o;
  if (backend == Backend::kIpm) {
    QpIpmSolver solver;
    solver.Setup(p);
    o.summary = solver.Solve();
    o.solution = solver.solution();
  } else {
    QpActiveSetSolver solver;
    o.summary = solver.Solve(p);
    o.solution = solver.solution();
  }
  return o;
}

class Backends : public ::testing::TestWithParam<Backend> {};

std::string Name(const ::testing::TestParamInfo<Backend>& info) {
  return info.param == Backend::kIpm ? "Ipm" : "ActiveSet";
}

TEST_P(Backends, QP_010_KnownSolutionRecovered) {
  int problems = 0;
  for (int n : {4, 10, 30}) {
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
      testing::KnownSolutionOptions options;
      options.num_variables = n;
      options.num_inequalities = 2 * n;
      options.num_equalities = n / 4;
      const testing::KnownSolutionQp k = testing::MakeKnownSolutionQp(options, seed * 7919 + n);
      SCOPED_TRACE("n " + std::to_string(n) + " seed " + std::to_string(seed));
      const Outcome o = SolveWith(GetParam(), k.problem);
      ASSERT_EQ(ToString(o.summary.status), "solved") << o.summary.BriefReport();
      const double scale = 1.0 + k.x.lpNorm<Eigen::Infinity>();
      EXPECT_LE((o.solution.x - k.x).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
      EXPECT_LE((o.solution.y - k.y).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + k.y.lpNorm<Eigen::Infinity>()));
      EXPECT_LE((o.solution.w - k.w).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + k.w.lpNorm<Eigen::Infinity>()));
      // Active set from the multipliers: nonzero exactly on the chosen sides, with their signs.
      for (int i = 0; i < k.problem.num_constraints(); ++i) {
        const double y = o.solution.y[i];
        switch (k.row_sides[i]) {
          case testing::QpActiveSide::kUpper: EXPECT_GT(y, 0.1) << "row " << i; break;
          case testing::QpActiveSide::kLower: EXPECT_LT(y, -0.1) << "row " << i; break;
          case testing::QpActiveSide::kInactive: EXPECT_NEAR(y, 0.0, 1e-6) << "row " << i; break;
          case testing::QpActiveSide::kEquality: break;
        }
      }
      for (int j = 0; j < k.problem.num_variables(); ++j) {
        const double w = o.solution.w[j];
        switch (k.bound_sides[j]) {
          case testing::QpActiveSide::kUpper: EXPECT_GT(w, 0.1) << "var " << j; break;
          case testing::QpActiveSide::kLower: EXPECT_LT(w, -0.1) << "var " << j; break;
          default: EXPECT_NEAR(w, 0.0, 1e-6) << "var " << j; break;
        }
      }
      const QpResiduals r = ComputeQpResiduals(k.problem, UpperTriangleOfP(k.problem), o.solution.x, o.solution.y,
                                               o.solution.w);
      EXPECT_TRUE(r.Within(1e-9, 1e-10)) << r.primal << " " << r.dual << " " << r.gap;
      ++problems;
    }
  }
  EXPECT_EQ(problems, 36);
}

TEST_P(Backends, QP_005_InfeasibleFamilies) {
  std::vector<QpProblem> problems;
  for (double margin : {1.0, 1e-3, 1e-6}) {
    problems.push_back(testing::BoxCut(margin));
    problems.push_back(testing::Rows(margin));
    problems.push_back(testing::InfeasibleMpc("LIPMWALK3", -1, margin));  // contradicts a real row
    problems.push_back(testing::InfeasibleMpc("LIPMWALK3", 1, margin));  // row 1 is empty: 0 ≥ l
  }
  for (const QpProblem& p : problems) {
    const Outcome o = SolveWith(GetParam(), p);
    ASSERT_EQ(ToString(o.summary.status), "primal_infeasible") << o.summary.BriefReport();
    EXPECT_TRUE(CheckPrimalInfeasibilityCertificate(p, o.solution.certificate_y, o.solution.certificate_w, 1e-8))
        << o.summary.BriefReport();
  }
  for (double margin : {0.0, -1e-6}) {
    const QpProblem p = testing::BoxCut(margin);
    const Outcome o = SolveWith(GetParam(), p);
    EXPECT_EQ(ToString(o.summary.status), "solved") << o.summary.BriefReport();
  }
}

TEST_P(Backends, QP_011_BothBackendsAgreeOnTheTestSets) {
  // The active set needs P positive definite: on the others it must say invalid_problem, and
  // the test confirms that P is indeed singular.
  int agreed = 0, refused = 0;
  for (const std::string set : {"mpc", "maros_meszaros"}) {
    for (const auto& [name, reference] : testing::ReadReference(set)) {
      const QpProblem p = ReadQpsFile((testing::QpDataDir() / set / (name + ".qps")).string());
      if (p.num_variables() > 500) continue;  // dense O(n²) per change of the active set
      SCOPED_TRACE(name);
      const Outcome o = SolveWith(GetParam(), p);
      if (GetParam() == Backend::kActiveSet && o.summary.status == QpStatus::kInvalidProblem) {
        const Eigen::MatrixXd dense = Eigen::MatrixXd(UpperTriangleOfP(p)).selfadjointView<Eigen::Upper>();
        const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues();
        EXPECT_LE(eig.minCoeff(), 1e-10 * std::max(1.0, eig.maxCoeff())) << o.summary.message;
        ++refused;
        continue;
      }
      ASSERT_EQ(ToString(o.summary.status), "solved") << o.summary.BriefReport();
      const QpResiduals r = ComputeQpResiduals(p, UpperTriangleOfP(p), o.solution.x, o.solution.y, o.solution.w);
      EXPECT_TRUE(r.Within(1e-9, 1e-10));
      EXPECT_LE(std::abs(r.objective - reference), 1e-6 * std::max(1.0, std::abs(reference)))
          << r.objective << " vs " << reference;
      ++agreed;
    }
  }
  EXPECT_GE(agreed, 30 + 10);
  if (GetParam() == Backend::kIpm) {
    EXPECT_EQ(refused, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Qp, Backends, ::testing::Values(Backend::kIpm, Backend::kActiveSet), Name);

TEST(ActiveSet, QP_011_PsdOnlyRefusedOrRegularized) {
  // P = diag(1, 0): not PD. Refused by default; with ρ > 0 the perturbed problem is solved and
  // judged on the original data.
  QpProblem p = testing::Ray(1.0);
  p.ub = Eigen::Vector3d(3.0, 5.0, 1.0);
  QpActiveSetSolver refuse;
  EXPECT_EQ(ToString(refuse.Solve(p).status), "invalid_problem");
  QpActiveSetSolver::Options o;
  o.regularization = 1e-12;
  o.eps_abs = 1e-6;
  o.eps_rel = 1e-6;
  QpActiveSetSolver regularized(o);
  const QpSummary& s = regularized.Solve(p);
  EXPECT_EQ(ToString(s.status), "solved") << s.BriefReport();
  EXPECT_NEAR(regularized.solution().x[0], 3.0, 1e-6);
  EXPECT_NEAR(regularized.solution().x[1], 5.0, 1e-6);
  QpActiveSetSolver::Options bad;
  bad.regularization = -1.0;
  QpActiveSetSolver invalid(bad);
  EXPECT_EQ(ToString(invalid.Solve(p).status), "invalid_options");
}

}  // namespace
}  // namespace polystance
