// Exact LP and the certified path (spec/lp_exact.md). Exact values are compared as rational
// strings; every verdict's evidence is also rechecked by the floating checkers from the data.
#include "polystance/lp_exact/exact_lp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "polystance/lp/certificates.h"
#include "polystance/testing/lp_random.h"

namespace polystance {
namespace {

using Lp = LpProblem<double>;
using Solver = Simplex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

using testing::MakeLp;
using testing::SolveCold;

// max x1 + x2  s.t.  3x1 + x2 ≤ 3,  x1 + 3x2 ≤ 2,  x ≥ 0: the vertex (7/8, 3/8), value 5/4.
Lp FiveQuarters() {
  Eigen::MatrixXd a(2, 4);
  a << 3, 1, 1, 0,  //
      1, 3, 0, 1;
  Eigen::VectorXd c(4);
  c << -1, -1, 0, 0;
  return MakeLp(a, Eigen::Vector2d(3, 2), c, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Constant(4, kInf));
}

// Within the floating optimality tolerance but not exactly optimal: from the basis {x1} the
// reduced cost of x2 is −1e−11 (> −τ = −2e−9), so the float solver stops at x1 = 1, objective −2,
// while exactly x2 = 2 is better by 2e−11.
Lp NearlyTiedObjective() {
  Eigen::MatrixXd a(1, 3);
  a << 2, 1, 1;
  Eigen::VectorXd c(3);
  c << -2, -1 - 1e-11, 0;
  return MakeLp(a, Eigen::VectorXd::Constant(1, 2), c, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Constant(3, kInf));
}

TEST(ExactLp, LPX_001_KnownLpHasExactRationalOptimum) {
  const ExactLpResult r = SolveExact(FiveQuarters());
  ASSERT_EQ(r.status, LpStatus::kOptimal) << r.BriefReport();
  EXPECT_EQ(r.objective, "-5/4");
  EXPECT_EQ(r.objective_value, -1.25);
  ASSERT_EQ(r.x.size(), 4u);
  EXPECT_EQ(r.x[0], "7/8");
  EXPECT_EQ(r.x[1], "3/8");
  EXPECT_EQ(r.x[2], "0");
  EXPECT_EQ(r.x[3], "0");
  ASSERT_EQ(r.y.size(), 2u);
  EXPECT_EQ(r.y[0], "-1/4");
  EXPECT_EQ(r.y[1], "-1/4");
  EXPECT_TRUE(r.verified);
  EXPECT_FALSE(r.certified);
  EXPECT_FALSE(r.fallback_used);
  EXPECT_TRUE(CheckOptimality(FiveQuarters(), r.x_value, r.y_value).ok(1e-15));
}

TEST(ExactLp, LPX_001_DoubleDataIsConvertedExactly) {
  // x = 0.1 (the double nearest 1/10 is 3602879701896397 / 2^55), min x.
  Lp p = MakeLp(Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Ones(1),
                Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, kInf));
  const ExactLpResult r = SolveExact(p);
  ASSERT_EQ(r.status, LpStatus::kOptimal);
  EXPECT_EQ(r.objective, "3602879701896397/36028797018963968");
  EXPECT_EQ(r.objective_value, 0.1);
  // 0.1 + 0.2 = 0.3 in rationals: the floating sum differs, the exact LP sees the exact data.
  Eigen::MatrixXd a(1, 2);
  a << 1, 1;
  p = MakeLp(a, Eigen::VectorXd::Constant(1, 0.3), Eigen::Vector2d(1, 1), Eigen::Vector2d(0.1, 0.2),
             Eigen::Vector2d(kInf, kInf));
  const ExactLpResult q = SolveExact(p);
  // 0.1 + 0.2 as doubles exceeds 0.3 as a double: exactly infeasible.
  EXPECT_EQ(q.status, LpStatus::kInfeasible) << q.BriefReport();
  EXPECT_TRUE(q.verified);
}

TEST(ExactLp, LPX_001_FreeVariablesAndInfiniteBounds) {
  // min x1 + 2 x2 with x1 free, x2 ≤ 3 (no lower bound), x1 − x2 = 1, x1 ≥ … via x1 + x2 ≥ −1 (slack ≥ 0).
  Eigen::MatrixXd a(2, 3);
  a << 1, -1, 0,  //
      1, 1, -1;
  Eigen::VectorXd c(3);
  c << 1, 2, 0;
  const Lp p = MakeLp(a, Eigen::Vector2d(1, -1), c, Eigen::Vector3d(-kInf, -kInf, 0), Eigen::Vector3d(kInf, 3, kInf));
  const ExactLpResult r = SolveExact(p);
  ASSERT_EQ(r.status, LpStatus::kOptimal) << r.BriefReport();
  // x1 = x2 + 1 and x1 + x2 ≥ −1 ⇒ x2 ≥ −1; the objective 3 x2 + 1 is least at x2 = −1: value −2.
  EXPECT_EQ(r.objective, "-2");
  EXPECT_EQ(r.x[0], "0");
  EXPECT_EQ(r.x[1], "-1");
  EXPECT_TRUE(r.verified);
}

TEST(ExactLp, LPX_001_ExtremeDoublesStayFiniteAndExact) {
  // The largest and a subnormal double are finite data, far below the ±2^4096 sentinels of ±∞.
  const double big = std::numeric_limits<double>::max(), tiny = std::numeric_limits<double>::denorm_min();
  Eigen::MatrixXd a(1, 2);
  a << tiny, 1;
  // min −x1  s.t.  tiny·x1 + x2 = 1,  0 ≤ x1 ≤ big,  x2 ≥ −big: x1 = big, x2 = 1 − tiny·big.
  const Lp p = MakeLp(a, Eigen::VectorXd::Ones(1), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, -big),
                      Eigen::Vector2d(big, kInf));
  const ExactLpResult r = SolveExact(p);
  ASSERT_EQ(r.status, LpStatus::kOptimal) << r.BriefReport();
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(r.objective_value, -big);
  EXPECT_EQ(r.x_value[0], big);
  EXPECT_NEAR(r.x_value[1], 1.0 - tiny * big, 1e-12);  // 1 − 2^−1074·(2 − 2^−52)·2^1023 ≈ 1 − 2^−50
  EXPECT_NE(r.x[1], "1");
}

TEST(ExactLp, LPX_002_StatusesAndNotRun) {
  const ExactLpResult fresh;
  EXPECT_EQ(fresh.status, LpStatus::kNotRun);
  EXPECT_EQ(fresh.message, "SolveExact was not called.");
  EXPECT_FALSE(fresh.verified);
  // Iteration limit: a problem that needs pivots, allowed none.
  ExactLpOptions options;
  options.max_iterations = 0;
  const ExactLpResult r = SolveExact(FiveQuarters(), options);
  EXPECT_EQ(r.status, LpStatus::kIterationLimit);
  EXPECT_FALSE(r.verified);
  EXPECT_NE(r.BriefReport().find("iteration_limit"), std::string::npos);
  // No rows: min over the box only.
  const Lp box = MakeLp(Eigen::MatrixXd::Zero(0, 2), Eigen::VectorXd::Zero(0), Eigen::Vector2d(1, -1),
                        Eigen::Vector2d(-0.5, 0), Eigen::Vector2d(1, 0.75));
  const ExactLpResult b = SolveExact(box);
  ASSERT_EQ(b.status, LpStatus::kOptimal);
  EXPECT_EQ(b.objective, "-5/4");
}

TEST(ExactLp, LPX_003_InfeasibleHasExactFarkasCertificate) {
  Eigen::MatrixXd a(1, 2);
  a << 1, 1;
  const Lp p = MakeLp(a, Eigen::VectorXd::Constant(1, 3), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0),
                      Eigen::Vector2d(1, 1));
  const ExactLpResult r = SolveExact(p);
  ASSERT_EQ(r.status, LpStatus::kInfeasible);
  EXPECT_TRUE(r.verified);
  ASSERT_EQ(r.farkas.size(), 1u);
  EXPECT_EQ(r.farkas[0], "1");  // normalized ‖y‖∞ = 1
  EXPECT_EQ(r.farkas_gap, "1");  // yᵀb − h(Aᵀy) = 3 − 2: the total infeasibility
  EXPECT_TRUE(CheckFarkasCertificate(p, r.farkas_value).valid(1e-9));
  std::string gap;
  EXPECT_TRUE(CheckFarkasExact(p, r.farkas_value, &gap));
  EXPECT_EQ(gap, "1");
  EXPECT_FALSE(CheckFarkasExact(p, -r.farkas_value, &gap));
}

TEST(ExactLp, LPX_003_FreeColumnsNeedExactlyZeroFarkasComponents) {
  // x1 + x2 = 1 and x1 + x2 = 1 + 2^−40 with x free: y = (−1, 1) has Aᵀy = 0 exactly, gap 2^−40.
  Eigen::MatrixXd a(2, 2);
  a << 1, 1,  //
      1, 1;
  const double eps = std::ldexp(1.0, -40);
  const Lp p = MakeLp(a, Eigen::Vector2d(1, 1 + eps), Eigen::Vector2d(0, 0), Eigen::Vector2d(-kInf, -kInf),
                      Eigen::Vector2d(kInf, kInf));
  const ExactLpResult r = SolveExact(p);
  ASSERT_EQ(r.status, LpStatus::kInfeasible) << r.BriefReport();
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(r.farkas_gap, "1/1099511627776");
  // A y with a nonzero component on a free column proves nothing: h = +∞.
  std::string gap;
  EXPECT_FALSE(CheckFarkasExact(p, Eigen::Vector2d(-1, 1 + 1e-9), &gap));
  EXPECT_EQ(gap, "inf");
}

TEST(ExactLp, LPX_004_UnboundedHasExactRayAndFeasiblePoint) {
  // min −x1  s.t.  x1 − x2 = 0, x ≥ 0.
  Eigen::MatrixXd a(1, 2);
  a << 1, -1;
  const Lp p = MakeLp(a, Eigen::VectorXd::Zero(1), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 0),
                      Eigen::Vector2d(kInf, kInf));
  const ExactLpResult r = SolveExact(p);
  ASSERT_EQ(r.status, LpStatus::kUnbounded);
  EXPECT_TRUE(r.verified);
  ASSERT_EQ(r.ray.size(), 2u);
  EXPECT_EQ(r.ray[0], "1");
  EXPECT_EQ(r.ray[1], "1");
  EXPECT_EQ(r.ray_slope, "-1");
  EXPECT_TRUE(CheckUnboundedRay(p, r.ray_value).valid(1e-12));
}

TEST(ExactLp, LPX_004_VerificationCanBeSwitchedOff) {
  ExactLpOptions options;
  options.verify = false;
  const ExactLpResult r = SolveExact(FiveQuarters(), options);
  ASSERT_EQ(r.status, LpStatus::kOptimal);
  EXPECT_EQ(r.objective, "-5/4");
}

TEST(ExactLp, LPX_005_CertifiesAnExactlyOptimalFloatingBasis) {
  const Lp p = FiveQuarters();
  const Solver::Summary s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kOptimal);
  const ExactLpResult r = CertifyFloatingOptimum(p, s);
  ASSERT_EQ(r.status, LpStatus::kOptimal) << r.BriefReport();
  EXPECT_TRUE(r.certified);
  EXPECT_FALSE(r.fallback_used);
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.objective, "-5/4");
  EXPECT_EQ(r.x[0], "7/8");
  EXPECT_EQ(r.basis, s.basis);
  // The basis overload gives the same.
  const ExactLpResult q = CertifyFloatingOptimum(p, s.basis);
  EXPECT_TRUE(q.certified);
  EXPECT_EQ(q.objective, "-5/4");
}

TEST(ExactLp, LPX_005_CertifiesAFloatingFarkasCertificate) {
  std::mt19937 rng(7);
  const Lp p = testing::RandomBoundedLp(rng, 6, 15, /*feasible=*/false);
  const Solver::Summary s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kInfeasible);
  const ExactLpResult r = CertifyFloatingOptimum(p, s);
  ASSERT_EQ(r.status, LpStatus::kInfeasible) << r.BriefReport();
  EXPECT_TRUE(r.certified);
  EXPECT_TRUE(r.verified);
  EXPECT_FALSE(r.fallback_used);
  ASSERT_EQ(r.farkas_value.size(), 6);
  EXPECT_EQ(r.farkas_value, s.farkas);  // the floating y itself is the exact proof
  EXPECT_NE(r.farkas_gap.front(), '-');
  EXPECT_NE(r.farkas_gap, "0");
}

TEST(ExactLp, LPX_006_FallbackWhenTheFloatingBasisIsNotExactlyOptimal) {
  const Lp p = NearlyTiedObjective();
  const Solver::Summary s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kOptimal);
  ASSERT_EQ(s.x[0], 1.0);  // the floating solver stopped at x1 = 1 (reduced cost of x2 within τ)
  const ExactLpResult r = CertifyFloatingOptimum(p, s);
  ASSERT_EQ(r.status, LpStatus::kOptimal) << r.BriefReport();
  EXPECT_FALSE(r.certified);
  EXPECT_TRUE(r.fallback_used);
  EXPECT_TRUE(r.verified);
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(r.x[0], "0");
  EXPECT_EQ(r.x[1], "2");
  EXPECT_NE(r.message.find("fallback"), std::string::npos);
  // The fallback reaches the same exact optimum as a cold exact solve.
  const ExactLpResult cold = SolveExact(p);
  EXPECT_EQ(r.objective, cold.objective);
  EXPECT_LT(r.objective_value, s.objective);
}

TEST(ExactLp, LPX_006_FloatingOptimumOfAnExactlyInfeasibleLpFallsBack) {
  // Rows within rounding of each other (spec LP-008): x1 + x2 = 1 and x1 + x2 = 1 + 6e−13 are
  // consistent within the floating tolerance (the float solver reports an optimum), exactly
  // they are not; the exact fallback from the floating basis proves it with an exact gap.
  Eigen::MatrixXd a(2, 2);
  a << 1, 1,  //
      1, 1;
  const Lp p = MakeLp(a, Eigen::Vector2d(1, 1 + 6e-13), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0),
                      Eigen::Vector2d(kInf, kInf));
  const Solver::Summary s = SolveCold(p);
  ASSERT_EQ(s.status, LpStatus::kOptimal) << s.BriefReport();
  const ExactLpResult r = CertifyFloatingOptimum(p, s);
  ASSERT_EQ(r.status, LpStatus::kInfeasible) << r.BriefReport();
  EXPECT_TRUE(r.verified);
  EXPECT_TRUE(r.fallback_used);
  EXPECT_FALSE(r.certified);
  EXPECT_NE(r.farkas_gap, "0");
  EXPECT_NE(r.farkas_gap.front(), '-');
}

TEST(ExactLp, LPX_006_IterationLimitedFloatSolveFallsBack) {
  Solver::Options options;
  options.max_iterations = 1;
  const Solver::Summary s = SolveCold(FiveQuarters(), options);
  ASSERT_EQ(s.status, LpStatus::kIterationLimit);
  const ExactLpResult r = CertifyFloatingOptimum(FiveQuarters(), s);
  ASSERT_EQ(r.status, LpStatus::kOptimal);
  EXPECT_TRUE(r.fallback_used);
  EXPECT_FALSE(r.certified);
  EXPECT_EQ(r.objective, "-5/4");
}

TEST(ExactLp, LPX_006_WarmExactSolveFromItsOwnBasisTakesNoIterations) {
  const ExactLpResult cold = SolveExact(FiveQuarters());
  const ExactLpResult warm = SolveExact(FiveQuarters(), cold.basis);
  ASSERT_EQ(warm.status, LpStatus::kOptimal);
  EXPECT_EQ(warm.iterations, 0);
  EXPECT_EQ(warm.objective, "-5/4");
}

TEST(ExactLp, LPX_007_InvalidInputNamesTheField) {
  auto message_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Lp p = FiveQuarters();
  p.A(1, 2) = nan;
  EXPECT_EQ(message_of([&] { SolveExact(p); }).rfind("A:", 0), 0u);
  p = FiveQuarters();
  p.b[0] = kInf;
  EXPECT_EQ(message_of([&] { SolveExact(p); }).rfind("b:", 0), 0u);
  p = FiveQuarters();
  p.c[3] = nan;
  EXPECT_EQ(message_of([&] { CertifyFloatingOptimum(p, SolveCold(FiveQuarters())); }).rfind("c:", 0), 0u);
  p = FiveQuarters();
  p.lower[1] = nan;
  EXPECT_EQ(message_of([&] { SolveExact(p); }).rfind("lower:", 0), 0u);
  p = FiveQuarters();
  p.upper[0] = -kInf;
  EXPECT_EQ(message_of([&] { SolveExact(p); }).rfind("upper:", 0), 0u);
  p = FiveQuarters();
  LpBasis wrong;
  wrong.structural.assign(3, VariableStatus::kBasic);
  EXPECT_EQ(message_of([&] { CertifyFloatingOptimum(p, wrong); }).rfind("basis:", 0), 0u);
  EXPECT_EQ(message_of([&] { CertifyFloatingOptimum(p, LpBasis{}); }).rfind("basis:", 0), 0u);
  EXPECT_EQ(message_of([&] { CheckFarkasExact(p, Eigen::Vector3d(1, 1, 1)); }).rfind("y:", 0), 0u);
  EXPECT_EQ(message_of([&] { CheckFarkasExact(p, Eigen::Vector2d(nan, 1)); }).rfind("y:", 0), 0u);
}

TEST(ExactLp, LPX_008_InvalidOptionsNeverRun) {
  ExactLpOptions options;
  options.max_iterations = -1;
  std::string why;
  EXPECT_FALSE(options.Validate(&why));
  EXPECT_EQ(why.rfind("max_iterations:", 0), 0u);
  const ExactLpResult r = SolveExact(FiveQuarters(), options);
  EXPECT_EQ(r.status, LpStatus::kInvalidOptions);
  EXPECT_EQ(r.message, why);
  EXPECT_TRUE(ExactLpOptions{}.Validate(nullptr));
}

TEST(ExactLp, LPX_009_RandomLpsAgreeWithFloatAndAreMostlyCertified) {
  std::mt19937 rng(2026);
  int optimal = 0, certified = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int m = 2 + trial % 9, n = m + 4 + (trial * 7) % 20;
    const Lp p = testing::RandomBoundedLp(rng, m, n, /*feasible=*/trial % 8 != 0);
    const Solver::Summary s = SolveCold(p);
    const ExactLpResult exact = SolveExact(p);
    ASSERT_TRUE(exact.verified) << exact.BriefReport();
    const ExactLpResult cert = CertifyFloatingOptimum(p, s);
    ASSERT_TRUE(cert.verified) << cert.BriefReport();
    ASSERT_EQ(exact.status, cert.status);
    if (exact.status != LpStatus::kOptimal) {
      EXPECT_EQ(exact.status, LpStatus::kInfeasible);
      continue;
    }
    ++optimal;
    ASSERT_EQ(s.status, LpStatus::kOptimal) << s.BriefReport();
    EXPECT_NEAR(s.objective, exact.objective_value, 1e-9 * (1 + std::abs(exact.objective_value)));
    EXPECT_EQ(cert.objective, exact.objective);  // the optimal value is unique, the vertex need not be
    EXPECT_NE(cert.certified, cert.fallback_used);
    if (cert.certified) ++certified;
  }
  ASSERT_GT(optimal, 25);
  EXPECT_GE(certified * 10, optimal * 9) << certified << " of " << optimal << " floating optima certified";
}

}  // namespace
}  // namespace polystance
