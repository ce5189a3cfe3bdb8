// Dense bounded-variable simplex (spec/lp.md). Every outcome is checked against evidence
// recomputed from the data (polystance/lp/certificates.h), never against the solver's own claims.
#include "polystance/lp/simplex.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "polystance/lp/certificates.h"
#include "polystance/testing/lp_random.h"

namespace polystance {
namespace {

using Lp = LpProblem<double>;
using Solver = Simplex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

using testing::MakeLp;
using testing::SolveCold;

void ExpectOptimalEvidence(const Lp& p, const Solver::Summary& s, double tol = 1e-9) {
  ASSERT_EQ(s.status, LpStatus::kOptimal) << s.FullReport();
  const LpOptimalityCheck check = CheckOptimality(p, s.x, s.y);
  EXPECT_TRUE(check.ok(tol)) << "residual " << check.primal_residual << " bounds " << check.bound_violation
                             << " dual " << check.dual_infeasibility << " gap " << check.duality_gap;
}

// Beale (1955): cycles under Dantzig's rule with smallest-index ties from the slack basis.
Lp Beale() {
  Eigen::MatrixXd a(3, 7);
  a << 1, 0, 0, 0.25, -8, -1, 9,  //
      0, 1, 0, 0.5, -12, -0.5, 3,  //
      0, 0, 1, 0, 0, 1, 0;
  Eigen::VectorXd c(7);
  c << 0, 0, 0, -0.75, 20, -0.5, 6;
  return MakeLp(a, Eigen::Vector3d(0, 0, 1), c, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Constant(7, kInf));
}

LpBasis SlackBasis(int n, int m, const std::vector<int>& basic) {
  LpBasis basis;
  basis.structural.assign(n, VariableStatus::kAtLower);
  basis.artificial.assign(m, VariableStatus::kAtLower);
  for (int j : basic) basis.structural[j] = VariableStatus::kBasic;
  return basis;
}

TEST(LpProblem, LP_001_ContractViolationsNameTheMember) {
  Lp p = MakeLp(Eigen::MatrixXd::Ones(2, 3), Eigen::Vector2d(1, 1), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero(),
                Eigen::Vector3d::Constant(kInf));
  EXPECT_NO_THROW(p.CheckContract());
  auto expect_throw = [](Lp bad, const std::string& name) {
    Solver solver;
    try {
      solver.Load(bad);
      ADD_FAILURE() << "no exception for " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(name + ":", 0), 0u) << e.what();
    }
  };
  Lp bad = p;
  bad.b = Eigen::Vector3d::Zero();
  expect_throw(bad, "b");
  bad = p;
  bad.A(1, 2) = std::nan("");
  expect_throw(bad, "A");
  bad = p;
  bad.c[0] = kInf;
  expect_throw(bad, "c");
  bad = p;
  bad.lower[1] = kInf;
  expect_throw(bad, "lower");
  bad = p;
  bad.upper[1] = -kInf;
  expect_throw(bad, "upper");
  bad = p;
  bad.lower[2] = 2.0;
  bad.upper[2] = 1.0;
  expect_throw(bad, "lower");
  bad = p;
  bad.upper.resize(2);
  expect_throw(bad, "upper");
}

TEST(Simplex, LP_002_StatusNamesAndNotRun) {
  EXPECT_STREQ(ToString(LpStatus::kOptimal), "optimal");
  EXPECT_STREQ(ToString(LpStatus::kInfeasible), "infeasible");
  EXPECT_STREQ(ToString(LpStatus::kUnbounded), "unbounded");
  EXPECT_STREQ(ToString(LpStatus::kIterationLimit), "iteration_limit");
  EXPECT_STREQ(ToString(LpStatus::kNumericalFailure), "numerical_failure");
  EXPECT_STREQ(ToString(LpStatus::kInvalidOptions), "invalid_options");
  EXPECT_STREQ(ToString(LpStatus::kNotRun), "not_run");
  Solver::Summary fresh;
  EXPECT_EQ(fresh.status, LpStatus::kNotRun);
  EXPECT_EQ(fresh.message, "Simplex::Solve was not called.");
  Solver solver;
  EXPECT_THROW(solver.Solve(&fresh), std::invalid_argument);  // no problem loaded
}

TEST(Simplex, LP_002_LP_007_SmallKnownLp) {
  // max 3x + 2y s.t. x + y + s1 = 4, x + 3y + s2 = 6, x ≤ 3: optimum x = 3, y = 1, value 11.
  Eigen::MatrixXd a(2, 4);
  a << 1, 1, 1, 0, 1, 3, 0, 1;
  Eigen::Vector4d c(-3, -2, 0, 0);
  Eigen::Vector4d u(3, kInf, kInf, kInf);
  const Lp p = MakeLp(a, Eigen::Vector2d(4, 6), c, Eigen::Vector4d::Zero(), u);
  const auto s = SolveCold(p);
  ExpectOptimalEvidence(p, s);
  EXPECT_NEAR(s.objective, -11.0, 1e-12);
  EXPECT_NEAR(s.x[0], 3.0, 1e-12);
  EXPECT_NEAR(s.x[1], 1.0, 1e-12);
  EXPECT_FALSE(s.warm_start);
  EXPECT_GT(s.pivots + s.bound_flips, 0);
  // Duals: y = (−2, 0) (row 1 binding); d_x = −3 + 2 = −1 ≤ 0 at its upper bound.
  EXPECT_NEAR(s.y[0], -2.0, 1e-12);
  EXPECT_NEAR(s.y[1], 0.0, 1e-12);
  EXPECT_NEAR(s.reduced_costs[0], -1.0, 1e-12);
}

TEST(Simplex, LP_002_LP_007_FreeAndNegativeBoundedVariables) {
  // min x0 + 2 x1 s.t. x0 − x1 = −3, x0 free, x1 ∈ [−1, 5]: x1 = −1, x0 = −4, value −6.
  Eigen::MatrixXd a(1, 2);
  a << 1, -1;
  const Lp p = MakeLp(a, Eigen::VectorXd::Constant(1, -3), Eigen::Vector2d(1, 2), Eigen::Vector2d(-kInf, -1),
                      Eigen::Vector2d(kInf, 5));
  const auto s = SolveCold(p);
  ExpectOptimalEvidence(p, s);
  EXPECT_NEAR(s.objective, -6.0, 1e-12);
  EXPECT_NEAR(s.x[0], -4.0, 1e-12);
}

// The residual is judged per row against the row's own terms (LP-007): a large row with a residual
// of 2e−6 is nearly satisfied, a row of magnitude 1e−6 with a residual of 1e−12 is not.
TEST(Certificates, LP_007_ResidualIsRelativeToEachRow) {
  Eigen::MatrixXd big(1, 2);
  big << 1e4, 1e4;
  const Lp p = MakeLp(big, Eigen::VectorXd::Constant(1, 2e-6), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                      Eigen::Vector2d::Constant(kInf));
  EXPECT_NEAR(CheckOptimality(p, Eigen::VectorXd(Eigen::VectorXd::Zero(2)), Eigen::VectorXd(Eigen::VectorXd::Zero(1))).primal_residual,
              2e-6 / (2e-6 + 1e4), 1e-20);
  Eigen::MatrixXd small(1, 1);
  small << 1e-6;
  const Lp q = MakeLp(small, Eigen::VectorXd::Constant(1, 1e-6), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
                      Eigen::VectorXd::Constant(1, kInf));
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0 + 1e-6);
  EXPECT_GT(CheckOptimality(q, x, Eigen::VectorXd(Eigen::VectorXd::Zero(1))).primal_residual, 1e-7);
}

// Found by the fuzzer (corpus regression_large_duals_gap): three nearly equal rows make the only
// feasible point x = (0, 1) and the duals ~1e18; the duality gap is judged against the terms of
// g(y), so the rounding of those duals does not pass for a wrong answer.
TEST(SimplexRegression, LP_007_LargeDualsOfAnIllConditionedBasis) {
  const double a = -1.8325506472120096e-06;
  Eigen::MatrixXd m(3, 2);
  m << a, a, a, a, -1.832550654317437e-06, a;
  const Lp p = MakeLp(m, Eigen::Vector3d(a, a, a), Eigen::Vector2d(-7870.745098039215, a), Eigen::Vector2d::Zero(),
                      Eigen::Vector2d::Constant(kInf));
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kOptimal) << s.FullReport();
  EXPECT_NEAR(s.x[0], 0.0, 1e-9);
  EXPECT_NEAR(s.x[1], 1.0, 1e-9);
  const auto check = CheckOptimality(p, s.x, s.y);
  EXPECT_TRUE(check.ok(1e-9)) << check.primal_residual << " " << check.dual_infeasibility << " " << check.duality_gap;
}

// The slope is judged against its own terms (LP-009): descending along a column whose cost is 1e−12
// of the largest cost is still a descent, at any scale of c.
TEST(Certificates, LP_009_SlopeIsRelativeToItsTerms) {
  Eigen::MatrixXd a(1, 2);
  a << 0, 1;
  const Lp p = MakeLp(a, Eigen::VectorXd::Zero(1), Eigen::Vector2d(-1e-6, 1e6), Eigen::Vector2d::Zero(),
                      Eigen::Vector2d::Constant(kInf));
  const auto check = CheckUnboundedRay(p, Eigen::VectorXd(Eigen::Vector2d(1, 0)));
  EXPECT_DOUBLE_EQ(check.slope, -1.0);
  EXPECT_TRUE(check.valid(1e-9));
  // Along (1, 1e−12) the two cost terms cancel: no descent.
  EXPECT_FALSE(CheckUnboundedRay(p, Eigen::VectorXd(Eigen::Vector2d(1, 1e-12))).valid(1e-9));
}

TEST(Simplex, LP_002_NoRowsAndFixedVariables) {
  Lp p = MakeLp(Eigen::MatrixXd(0, 3), Eigen::VectorXd(0), Eigen::Vector3d(1, -1, 4), Eigen::Vector3d(0, 0, 2),
                Eigen::Vector3d(1, 1, 2));
  const auto s = SolveCold(p);
  ExpectOptimalEvidence(p, s);
  EXPECT_NEAR(s.objective, -1.0 + 8.0, 1e-12);
}

// LP-018: a solve that ends is returned as it is; with a cap nothing meets, the textbook and the
// own-options cold restarts both run, every iteration is counted and the options come back
// unchanged. (The restarts rescuing real stalls: RPH-005's and VER-009's set-454 regressions.)
TEST(Simplex, LP_018_SolveWithRestartsRunsTheColdRestartsAfterAStall) {
  const Lp p = Beale();
  Solver direct;
  direct.Load(p);
  Solver::Summary once, s;
  ASSERT_EQ(direct.Solve(&once), LpStatus::kOptimal);
  Solver restarted;
  restarted.Load(p);
  ASSERT_EQ(SolveWithRestarts(restarted, &s), LpStatus::kOptimal) << s.FullReport();
  ExpectOptimalEvidence(p, s);
  EXPECT_EQ(s.iterations, once.iterations);  // no restart

  for (bool harris : {true, false}) {
    Solver::Options tiny;
    tiny.max_iterations = 1;
    tiny.harris_ratio_test = harris;
    Solver capped(tiny);
    capped.Load(p);
    EXPECT_EQ(SolveWithRestarts(capped, &s), LpStatus::kIterationLimit);
    EXPECT_EQ(s.iterations, harris ? 3 : 2);  // first, textbook (with Harris only), own options
    EXPECT_EQ(capped.options().harris_ratio_test, harris);
    EXPECT_EQ(capped.options().max_iterations, 1);
  }
}

TEST(Simplex, LP_005_BealeCyclesWithoutAntiCyclingAndSolvesWithIt) {
  const Lp p = Beale();
  Solver::Options naive;
  naive.anti_cycling = false;
  naive.harris_ratio_test = false;
  naive.max_iterations = 500;
  Solver solver(naive);
  solver.Load(p);
  solver.SetBasis(SlackBasis(7, 3, {0, 1, 2}));
  Solver::Summary s;
  EXPECT_EQ(solver.Solve(&s), LpStatus::kIterationLimit) << s.FullReport();
  EXPECT_EQ(s.degenerate_pivots, s.pivots);  // every pivot of the cycle is degenerate

  for (bool harris : {false, true}) {
    Solver::Options guarded;
    guarded.harris_ratio_test = harris;
    Solver fixed(guarded);
    fixed.Load(p);
    fixed.SetBasis(SlackBasis(7, 3, {0, 1, 2}));
    ASSERT_EQ(fixed.Solve(&s), LpStatus::kOptimal) << s.FullReport();
    ExpectOptimalEvidence(p, s);
    EXPECT_NEAR(s.objective, -1.25, 1e-12);
    if (!harris) {
      EXPECT_GT(s.bland_pivots, 0) << "the textbook rule needs the fallback here";
    }
  }
  Solver::Options bland;
  bland.pricing = Solver::Pricing::kBland;
  const auto cold = SolveCold(p, bland);
  ExpectOptimalEvidence(p, cold);
  EXPECT_NEAR(cold.objective, -1.25, 1e-12);
}

TEST(Simplex, LP_005_HighlyDegenerateAssignmentLp) {
  // 5×5 assignment polytope (every vertex massively degenerate): min Σ c_ij x_ij.
  const int k = 5;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cost(0, 3);  // many ties
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * k, k * k);
  Eigen::VectorXd c(k * k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      a(i, i * k + j) = 1;
      a(k + j, i * k + j) = 1;
      c[i * k + j] = cost(rng);
    }
  const Lp p = MakeLp(a, Eigen::VectorXd::Ones(2 * k), c, Eigen::VectorXd::Zero(k * k),
                      Eigen::VectorXd::Constant(k * k, kInf));
  const auto s = SolveCold(p);
  ExpectOptimalEvidence(p, s);  // rank(A) = 2k − 1: one artificial stays basic at 0
  // Brute force over the 120 permutations.
  std::vector<int> perm = {0, 1, 2, 3, 4};
  double best = kInf;
  do {
    double v = 0;
    for (int i = 0; i < k; ++i) v += c[i * k + perm[i]];
    best = std::min(best, v);
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_NEAR(s.objective, best, 1e-9);
}

TEST(Simplex, LP_008_InfeasibleWithCheckedFarkasCertificate) {
  // x0 + x1 = −1, x ≥ 0.
  Eigen::MatrixXd a(1, 2);
  a << 1, 1;
  const Lp p = MakeLp(a, Eigen::VectorXd::Constant(1, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d::Zero(),
                      Eigen::Vector2d::Constant(kInf));
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kInfeasible) << s.FullReport();
  const auto check = CheckFarkasCertificate(p, s.farkas);
  EXPECT_TRUE(check.valid(1e-9)) << check.gap;
  EXPECT_NEAR(check.gap, 1.0, 1e-12);
  // A wrong certificate fails the check: y = +1 gives yᵀb = −1 < h = +∞.
  EXPECT_FALSE(CheckFarkasCertificate(p, Eigen::VectorXd(Eigen::VectorXd::Constant(1, 1.0))).valid(1e-9));
}

TEST(Simplex, LP_008_InfeasibleBoxesAndRandom) {
  // Two rows that contradict only through the bounds: x0 + x1 = 3, x0 − x1 = 0, x ∈ [0, 1].
  Eigen::MatrixXd a(2, 2);
  a << 1, 1, 1, -1;
  const Lp p = MakeLp(a, Eigen::Vector2d(3, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones());
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kInfeasible);
  EXPECT_TRUE(CheckFarkasCertificate(p, s.farkas).valid(1e-9));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Lp q = testing::RandomBoundedLp(rng, 1 + trial % 4, 5 + trial % 5, /*feasible=*/false);
    const auto r = SolveCold(q);
    ASSERT_EQ(r.status, LpStatus::kInfeasible) << "trial " << trial;
    EXPECT_TRUE(CheckFarkasCertificate(q, r.farkas).valid(1e-9)) << "trial " << trial;
  }
}

// The relative gap is measured against the terms it is summed from, so scaling the whole problem
// (here by 1e−6 and 1e+6) leaves it unchanged and a certificate on small data is judged like one on
// unit data.
TEST(Simplex, LP_008_RelativeGapIsScaleInvariant) {
  Eigen::MatrixXd a(2, 2);
  a << 1, 1, 1, -1;
  const Lp p = MakeLp(a, Eigen::Vector2d(3, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones());
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kInfeasible);
  const auto unit = CheckFarkasCertificate(p, s.farkas);
  for (double scale : {1e-6, 1e6, 1e-200}) {
    Lp q = p;
    q.A *= scale;
    q.b *= scale;
    const auto scaled = CheckFarkasCertificate(q, s.farkas);
    EXPECT_NEAR(scaled.relative_gap, unit.relative_gap, 1e-12 * unit.relative_gap) << scale;
    EXPECT_TRUE(scaled.valid(1e-9)) << scale;
  }
}

// Found by the fuzzer (corpus regression_farkas_small_scale_*): rows of magnitude 1.8e−6 ask
// x = 1 and x = 0.9999999089; the certificate's gap 1.7e−13 is 9e−8 of its terms, a valid proof
// that an absolute floor of 1 in the normalisation used to reject.
TEST(SimplexRegression, LP_008_SmallScaleInfeasibilityIsCertified) {
  const double a2 = -1.8325506472120096e-06;
  Eigen::MatrixXd a(4, 1);
  a << -1.8325506472119698e-06, a2, a2, a2;
  const Lp p = MakeLp(a, Eigen::Vector4d(-1.8325504802344667e-06, a2, a2, a2), Eigen::VectorXd::Constant(1, a2),
                      Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, kInf));
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kInfeasible) << s.FullReport();
  const auto check = CheckFarkasCertificate(p, s.farkas);
  EXPECT_TRUE(check.valid(1e-9)) << check.gap << " " << check.relative_gap;
  EXPECT_GT(check.relative_gap, 1e-8);
}

// Found by the fuzzer (corpus regression_farkas_uncertified): x₁ + x₂ = 1 and
// x₁ + (1 − 1.6e−8)x₂ = 1 + 6e−13, x ≥ 0, is infeasible, but a 6e−13 relative change of b makes it
// feasible; the only certificate has a gap at rounding level, so no verdict is given.
TEST(SimplexRegression, LP_008_UncertifiedInfeasibilityIsANumericalFailure) {
  const double a = -1.8325506472120096e-06;
  Eigen::MatrixXd m(2, 2);
  m << a, a, a, -1.8325506187903002e-06;
  const Lp p = MakeLp(m, Eigen::Vector2d(a, -1.8325506472131076e-06), Eigen::Vector2d(1.8325506445751995e-06, a),
                      Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kInf));
  for (const bool harris : {false, true}) {
    Solver::Options options;
    options.harris_ratio_test = harris;
    Solver solver(options);
    solver.Load(p);
    Solver::Summary s;
    const LpStatus status = solver.Solve(&s);
    if (status == LpStatus::kInfeasible) {
      EXPECT_TRUE(CheckFarkasCertificate(p, s.farkas).valid(1e-9)) << s.FullReport();
    } else if (status == LpStatus::kOptimal) {
      EXPECT_TRUE(CheckOptimality(p, s.x, s.y).ok(1e-9)) << s.FullReport();
    } else {
      EXPECT_EQ(status, LpStatus::kNumericalFailure) << s.FullReport();
      EXPECT_NE(s.message.find("not certified"), std::string::npos) << s.message;
    }
  }
}

TEST(Simplex, LP_009_UnboundedWithCheckedRay) {
  // min −x0 s.t. x0 − x1 = 0, x ≥ 0: the ray (1, 1).
  Eigen::MatrixXd a2(1, 2);
  a2 << 1, -1;
  const Lp p = MakeLp(a2, Eigen::VectorXd::Zero(1), Eigen::Vector2d(-1, 0), Eigen::Vector2d::Zero(),
                      Eigen::Vector2d::Constant(kInf));
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kUnbounded) << s.FullReport();
  const auto check = CheckUnboundedRay(p, s.ray);
  EXPECT_TRUE(check.valid(1e-9)) << check.residual << " " << check.cone_violation << " " << check.slope;
  EXPECT_NEAR(s.ray[0], 1.0, 1e-12);
  EXPECT_NEAR(s.ray[1], 1.0, 1e-12);
  // The reported point is feasible, so the ray proves unboundedness.
  EXPECT_LE(CheckOptimality(p, s.x, Eigen::VectorXd(Eigen::VectorXd::Zero(1))).primal_residual, 1e-12);
  // A free variable going to −∞ while x1 ≥ −1 grows: the ray (−1, 1, 0).
  Eigen::MatrixXd a3(1, 3);
  a3 << 1, 1, -1;
  const Lp q = MakeLp(a3, Eigen::VectorXd::Constant(1, 2), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-kInf, -1, 0),
                      Eigen::Vector3d(kInf, kInf, kInf));
  const auto r = SolveCold(q);
  ASSERT_EQ(r.status, LpStatus::kUnbounded);
  EXPECT_TRUE(CheckUnboundedRay(q, r.ray).valid(1e-9));
  EXPECT_FALSE(CheckUnboundedRay(q, Eigen::VectorXd(-r.ray)).valid(1e-9));
}

TEST(Simplex, LP_010_InvalidOptionsNeverRun) {
  Solver::Options options;
  std::string why;
  EXPECT_TRUE(options.Validate(&why));
  EXPECT_TRUE(why.empty());
  auto expect_invalid = [](Solver::Options o, const std::string& field) {
    std::string reason;
    EXPECT_FALSE(o.Validate(&reason));
    EXPECT_EQ(reason.rfind(field + ":", 0), 0u) << reason;
    Solver solver(o);
    solver.Load(Beale());
    Solver::Summary s;
    EXPECT_EQ(solver.Solve(&s), LpStatus::kInvalidOptions);
    EXPECT_EQ(s.iterations, 0);
    EXPECT_EQ(s.message, reason);
  };
  options.primal_feasibility_tolerance = -1e-9;
  expect_invalid(options, "primal_feasibility_tolerance");
  options = {};
  options.optimality_tolerance = std::nan("");
  expect_invalid(options, "optimality_tolerance");
  options = {};
  options.phase1_tolerance = -1e-12;
  expect_invalid(options, "phase1_tolerance");
  options = {};
  options.pivot_tolerance = 1.0;
  expect_invalid(options, "pivot_tolerance");
  options = {};
  options.refactor_interval = 0;
  expect_invalid(options, "refactor_interval");
  options = {};
  options.residual_check_interval = 0;
  expect_invalid(options, "residual_check_interval");
  options = {};
  options.degenerate_pivots_before_bland = 0;
  expect_invalid(options, "degenerate_pivots_before_bland");
  options = {};
  options.max_iterations = -1;
  expect_invalid(options, "max_iterations");
}

TEST(Simplex, LP_004_WarmStartFromOptimalBasis) {
  std::mt19937 rng(3);
  int cold_pivots = 0, warm_pivots = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Lp p = testing::RandomBoundedLp(rng, 12, 30);
    Solver warm;
    warm.Load(p);
    Solver::Summary first;
    ASSERT_EQ(warm.Solve(&first), LpStatus::kOptimal);
    // A nearby objective: the old optimal basis is primal feasible and close to optimal.
    std::normal_distribution<double> noise(0.0, 0.3);
    Lp q = p;
    for (int j = 0; j < q.c.size(); ++j) q.c[j] += noise(rng);
    warm.SetObjective(q.c);
    Solver::Summary s;
    ASSERT_EQ(warm.Solve(&s), LpStatus::kOptimal);
    EXPECT_TRUE(s.warm_start);
    EXPECT_EQ(s.phase1_iterations, 0) << "the feasible set did not change";
    ExpectOptimalEvidence(q, s);
    const auto cold = SolveCold(q);
    ExpectOptimalEvidence(q, cold);
    EXPECT_NEAR(s.objective, cold.objective, 1e-9 * (1 + std::abs(cold.objective)));
    cold_pivots += cold.iterations;
    warm_pivots += s.iterations;
  }
  EXPECT_LT(warm_pivots * 2, cold_pivots) << "warm " << warm_pivots << " cold " << cold_pivots;
  // Re-solving the same objective from its optimal basis takes no iteration.
  const Lp p = testing::RandomBoundedLp(rng, 8, 20);
  Solver solver;
  solver.Load(p);
  Solver::Summary s;
  ASSERT_EQ(solver.Solve(&s), LpStatus::kOptimal);
  const double objective = s.objective;
  ASSERT_EQ(solver.Solve(&s), LpStatus::kOptimal);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_DOUBLE_EQ(s.objective, objective);
}

TEST(Simplex, LP_006_ExportedBasisRestartsAnotherSolver) {
  std::mt19937 rng(5);
  const Lp p = testing::RandomBoundedLp(rng, 6, 14);
  const auto first = SolveCold(p);
  ASSERT_EQ(first.status, LpStatus::kOptimal);
  int basic = 0;
  for (auto st : first.basis.structural) basic += st == VariableStatus::kBasic;
  for (auto st : first.basis.artificial) basic += st == VariableStatus::kBasic;
  EXPECT_EQ(basic, 6);
  Solver other;
  other.Load(p);
  other.SetBasis(first.basis);
  Solver::Summary s;
  ASSERT_EQ(other.Solve(&s), LpStatus::kOptimal);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_NEAR(s.objective, first.objective, 1e-12);
  // Malformed bases are contract violations.
  LpBasis bad = first.basis;
  bad.structural.pop_back();
  EXPECT_THROW(other.SetBasis(bad), std::invalid_argument);
  bad = first.basis;
  for (auto& st : bad.structural)
    if (st == VariableStatus::kBasic) {
      st = VariableStatus::kAtLower;
      break;
    }
  EXPECT_THROW(other.SetBasis(bad), std::invalid_argument);
}

TEST(Simplex, LP_011_DependentBasisIsRepaired) {
  // Columns 0 and 1 are parallel: the basis {0, 1} is singular.
  Eigen::MatrixXd a(2, 3);
  a << 1, 2, 0, 1, 2, 1;
  const Lp p = MakeLp(a, Eigen::Vector2d(2, 3), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero(),
                      Eigen::Vector3d::Constant(10));
  Solver solver;
  solver.Load(p);
  solver.SetBasis(SlackBasis(3, 2, {0, 1}));
  Solver::Summary s;
  ASSERT_EQ(solver.Solve(&s), LpStatus::kOptimal) << s.FullReport();
  EXPECT_GE(s.basis_repairs, 1);
  ExpectOptimalEvidence(p, s);
  EXPECT_NEAR(s.objective, SolveCold(p).objective, 1e-12);
}

TEST(Simplex, LP_003_RefactorizationScheduleKeepsResidualsSmall) {
  std::mt19937 rng(17);
  for (int interval : {1, 3, 64}) {
    Solver::Options options;
    options.refactor_interval = interval;
    options.residual_check_interval = 1;
    const Lp p = testing::RandomBoundedLp(rng, 20, 45);
    const auto s = SolveCold(p, options);
    ExpectOptimalEvidence(p, s);
    EXPECT_LE(s.max_residual, 1e-12) << "interval " << interval;
    if (interval < s.pivots) {
      EXPECT_GE(s.refactorizations, s.pivots / interval) << "interval " << interval;
    }
  }
}

TEST(Simplex, LP_003_FewPivotVerdictsNeedNoSecondFactorization) {
  // (d): a verdict on values from a fresh factorization, or at most residual_check_interval etas
  // old with tiny checked residuals, is accepted as it stands; older values are refactorized first.
  std::mt19937 rng(31);
  int few = 0, many = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Lp p = testing::RandomBoundedLp(rng, 6, 14);
    Solver solver;
    solver.Load(p);
    Solver::Summary cold, again;
    ASSERT_EQ(solver.Solve(&cold), LpStatus::kOptimal);
    ExpectOptimalEvidence(p, cold);
    if (cold.pivots <= Solver::Options{}.residual_check_interval) {
      EXPECT_EQ(cold.refactorizations, 1) << "trial " << trial << ": only the crash basis is factorized";
      ++few;
    }
    // Setting the optimal basis again makes the re-solve factorize it afresh: that confirms the verdict.
    solver.SetBasis(cold.basis);
    ASSERT_EQ(solver.Solve(&again), LpStatus::kOptimal);
    EXPECT_EQ(again.pivots, 0);
    EXPECT_EQ(again.refactorizations, 1);
    ExpectOptimalEvidence(p, again);
    // With residual_check_interval 1 a verdict after two or more pivots is refactorized first.
    Solver::Options strict;
    strict.residual_check_interval = 1;
    const auto checked = SolveCold(p, strict);
    ExpectOptimalEvidence(p, checked);
    EXPECT_NEAR(checked.objective, cold.objective, 1e-9 * (1 + std::abs(cold.objective))) << "trial " << trial;
    if (checked.pivots >= 2) {
      EXPECT_GE(checked.refactorizations, 2) << "trial " << trial;
      ++many;
    }
  }
  EXPECT_GT(few, 0);
  EXPECT_GT(many, 0);
}

TEST(Simplex, LP_003_IllConditionedRowsStayAccurate) {
  // Rows scaled over 12 orders of magnitude: the evidence check is relative, per row.
  std::mt19937 rng(23);
  Lp p = testing::RandomBoundedLp(rng, 4, 10);
  for (int i = 0; i < p.rows(); ++i) {
    const double scale = std::pow(10.0, -6 + (12.0 * i) / (p.rows() - 1));
    p.A.row(i) *= scale;
    p.b[i] *= scale;
  }
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kOptimal) << s.FullReport();
  const auto brute = testing::BruteForceLp(p, 1e-7);
  ASSERT_TRUE(brute.objective.has_value());
  EXPECT_NEAR(s.objective, *brute.objective, 1e-7 * (1 + std::abs(*brute.objective)));
}

TEST(Simplex, LP_013_BoundChangeRestartsFromPreviousBasis) {
  std::mt19937 rng(29);
  for (int trial = 0; trial < 30; ++trial) {
    const Lp p = testing::RandomBoundedLp(rng, 5, 12);
    Solver solver;
    solver.Load(p);
    Solver::Summary s;
    ASSERT_EQ(solver.Solve(&s), LpStatus::kOptimal);
    // Fix a basic variable somewhere inside its range: the old basis turns infeasible.
    Lp q = p;
    int j = 0;
    while (s.basis.structural[j] != VariableStatus::kBasic) ++j;
    const double value = 0.5 * (p.lower[j] + p.upper[j]);
    q.lower[j] = q.upper[j] = value;
    solver.SetVariableBounds(j, value, value);
    Solver::Summary w;
    solver.Solve(&w);
    EXPECT_TRUE(w.warm_start);
    const auto brute = testing::BruteForceLp(q);
    if (brute.objective) {
      ASSERT_EQ(w.status, LpStatus::kOptimal) << "trial " << trial;
      ExpectOptimalEvidence(q, w);
      EXPECT_NEAR(w.objective, *brute.objective, 1e-9 * (1 + std::abs(*brute.objective)));
    } else {
      ASSERT_EQ(w.status, LpStatus::kInfeasible) << "trial " << trial;
      EXPECT_TRUE(CheckFarkasCertificate(q, w.farkas).valid(1e-9));
    }
  }
  Solver solver;
  solver.Load(Beale());
  EXPECT_THROW(solver.SetVariableBounds(7, 0, 1), std::invalid_argument);
  EXPECT_THROW(solver.SetVariableBounds(0, 2, 1), std::invalid_argument);
}

TEST(Simplex, LP_017_ReducedCostsOnlyWhenReported) {
  std::mt19937 rng(2027);
  int optimal = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Lp p = testing::RandomBoundedLp(rng, 1 + trial % 4, 3 + trial % 5, trial % 5 != 0);
    Solver::Options quiet;
    quiet.report_reduced_costs = false;
    const auto with = SolveCold(p, {});
    const auto without = SolveCold(p, quiet);
    ASSERT_EQ(with.status, without.status) << "trial " << trial;
    EXPECT_EQ(with.basis, without.basis) << "trial " << trial;
    EXPECT_EQ(with.iterations, without.iterations);
    EXPECT_EQ(with.x, without.x);
    EXPECT_EQ(with.y, without.y);
    EXPECT_EQ(with.objective, without.objective);
    EXPECT_EQ(without.reduced_costs.size(), 0);
    ASSERT_EQ(with.reduced_costs.size(), p.A.cols());
    if (with.status != LpStatus::kOptimal) continue;
    ++optimal;
    const Eigen::VectorXd d = p.c - p.A.transpose() * with.y;
    EXPECT_LE((with.reduced_costs - d).cwiseAbs().maxCoeff(), 1e-12 * (1 + d.cwiseAbs().maxCoeff())) << "trial " << trial;
  }
  EXPECT_GT(optimal, 20);
}

TEST(Simplex, LP_014_RandomLpsAgreeWithVertexEnumeration) {
  std::mt19937 rng(2026);
  int infeasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int m = trial % 4;
    const int n = m + 1 + (trial / 4) % 5;
    const bool feasible = trial % 7 != 0;
    const Lp p = testing::RandomBoundedLp(rng, m, n, feasible);
    for (auto pricing : {Solver::Pricing::kDantzig, Solver::Pricing::kDevex, Solver::Pricing::kBland}) {
      Solver::Options options;
      options.pricing = pricing;
      const auto s = SolveCold(p, options);
      const auto brute = testing::BruteForceLp(p);
      if (brute.objective) {
        ASSERT_EQ(s.status, LpStatus::kOptimal) << "trial " << trial << "\n" << s.FullReport();
        ExpectOptimalEvidence(p, s);
        EXPECT_NEAR(s.objective, *brute.objective, 1e-9 * (1 + std::abs(*brute.objective))) << "trial " << trial;
      } else {
        ASSERT_EQ(s.status, LpStatus::kInfeasible) << "trial " << trial;
        EXPECT_TRUE(CheckFarkasCertificate(p, s.farkas).valid(1e-9)) << "trial " << trial;
        ++infeasible;
      }
    }
  }
  EXPECT_GT(infeasible, 20);
}

}  // namespace
}  // namespace polystance

namespace polystance {
namespace {

// Found by fuzz/lp_fuzzer.cc (corpus file regression_denormal_row_scale): a row whose largest
// entry is subnormal made the power-of-two row scale overflow to +inf and the duals NaN.
TEST(SimplexRegression, LP_015_SubnormalRowKeepsFiniteDuals) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 3);
  a(0, 0) = 6.54405e-125;
  a(1, 0) = 3.44216e-319;
  const Lp p = MakeLp(a, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                      Eigen::Vector3d::Constant(kInf));
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kOptimal) << s.FullReport();
  EXPECT_TRUE(s.y.allFinite());
  EXPECT_TRUE(s.x.allFinite());
  EXPECT_TRUE(CheckOptimality(p, s.x, s.y).ok(1e-12));
}

// Found by the fuzzer (regression_tiny_data_certificate): data of magnitude 1e−42 … 1e−312 is
// infeasible; with the scale-free relative gap its certificate is a valid proof.
TEST(SimplexRegression, LP_015_TinyDataCertificateHasPositiveGap) {
  Eigen::MatrixXd a(4, 1);
  a << 1, 1, 5.43231e-312, 1.04103e-42;
  const Lp p = MakeLp(a, Eigen::Vector4d(1.04103e-42, 1.04103e-42, 1.04103e-42, 8.96837e-44),
                      Eigen::VectorXd::Constant(1, 1.04103e-42), Eigen::VectorXd::Zero(1),
                      Eigen::VectorXd::Constant(1, kInf));
  const auto s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kInfeasible) << s.FullReport();
  EXPECT_GT(CheckFarkasCertificate(p, s.farkas).gap, 0.0);
  EXPECT_TRUE(CheckFarkasCertificate(p, s.farkas).valid(1e-9)) << CheckFarkasCertificate(p, s.farkas).relative_gap;
}

}  // namespace
}  // namespace polystance

namespace polystance {
namespace {

using LongLp = LpProblem<long double>;
using LongSolver = Simplex<long double>;

LongLp Widen(const LpProblem<double>& p) { return CastLpProblem<long double>(p); }

// The settings of the precision boost (EXP-006): τ = 0, so only the rounding floor of LP-010
// (ε = 2⁻⁶³) decides optimality.
LongSolver::Summary SolveLongDouble(const LpProblem<double>& p) {
  LongSolver::Options options;
  options.optimality_tolerance = 0.0L;
  options.phase1_tolerance = 1e-12L;
  LongSolver solver(options);
  solver.Load(Widen(p));
  LongSolver::Summary s;
  solver.Solve(&s);
  return s;
}

void ExpectSameOptimum(const LpProblem<double>& p, const LongSolver::Summary& l, double objective) {
  ASSERT_EQ(l.status, LpStatus::kOptimal) << l.FullReport();
  EXPECT_NEAR(static_cast<double>(l.objective), objective, 1e-12 * (1.0 + std::abs(objective)));
  const Eigen::VectorXd x = l.x.cast<double>(), y = l.y.cast<double>();
  const LpOptimalityCheck check = CheckOptimality(p, x, y);
  EXPECT_TRUE(check.ok(1e-12)) << "residual " << check.primal_residual << " bounds " << check.bound_violation
                               << " dual " << check.dual_infeasibility << " gap " << check.duality_gap;
}

TEST(Simplex, LP_016_LongDoubleRoundingUnitComesFromTheType) {
  static_assert(LpScalarTraits<double>::Epsilon() == 0x1p-52);
  static_assert(LpScalarTraits<long double>::Epsilon() ==
                static_cast<double>(std::numeric_limits<long double>::epsilon()));
  EXPECT_LE(LpScalarTraits<long double>::Epsilon(), LpScalarTraits<double>::Epsilon());
  EXPECT_EQ(LpScalarTraits<long double>::RowScale(8.0L), 0.125L);
  EXPECT_EQ(LpScalarTraits<long double>::RowScale(0.0L), 1.0L);
  EXPECT_TRUE(LongSolver::Options().Validate(nullptr));
}

TEST(Simplex, LP_016_LongDoubleSolvesLikeDouble) {
  {  // LP_002_LP_007_SmallKnownLp: optimum x = (3, 1), value −11.
    Eigen::MatrixXd a(2, 4);
    a << 1, 1, 1, 0, 1, 3, 0, 1;
    const Lp p = MakeLp(a, Eigen::Vector2d(4, 6), Eigen::Vector4d(-3, -2, 0, 0), Eigen::Vector4d::Zero(),
                        Eigen::Vector4d(3, kInf, kInf, kInf));
    const auto l = SolveLongDouble(p);
    ExpectSameOptimum(p, l, -11.0);
    EXPECT_NEAR(static_cast<double>(l.x[0]), 3.0, 1e-15);
    EXPECT_NEAR(static_cast<double>(l.x[1]), 1.0, 1e-15);
  }
  {  // Beale's cycling example: anti-cycling works in long double too.
    const Lp p = Beale();
    ExpectSameOptimum(p, SolveLongDouble(p), -1.25);
  }
  // Random bounded LPs (as LP-014): the same verdict and optimum as double, infeasible with a
  // certificate that checks.
  std::mt19937 rng(2027);
  int optimal = 0, infeasible = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 1 + trial % 5;
    const int n = m + 1 + (trial / 5) % 6;
    const Lp p = testing::RandomBoundedLp(rng, m, n, trial % 7 != 0);
    const auto d = SolveCold(p);
    const auto l = SolveLongDouble(p);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_EQ(l.status, d.status) << l.FullReport();
    if (d.status == LpStatus::kOptimal) {
      ExpectSameOptimum(p, l, d.objective);
      ++optimal;
    } else {
      const Eigen::VectorXd farkas = l.farkas.cast<double>();
      EXPECT_TRUE(CheckFarkasCertificate(p, farkas).valid(1e-9));
      ++infeasible;
    }
  }
  EXPECT_GT(optimal, 150);
  EXPECT_GT(infeasible, 10);
}

}  // namespace
}  // namespace polystance
