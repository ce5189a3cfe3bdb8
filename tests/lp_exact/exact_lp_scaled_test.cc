// ExactLp: one LP re-solved with exact scaled column bounds, the fast certified path and its
// fallback (spec/lp_exact.md LPX-010…LPX-012).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "lp_exact/gmpq_lp_traits.h"
#include "polystance/lp_exact/exact_lp.h"
#include "polystance/testing/expect_invalid_argument.h"
#include "polystance/testing/lp_random.h"

namespace polystance {
namespace {

using Lp = LpProblem<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();
using testing::MakeLp;

// x0 + x1 = b0, x0 free (bounds set per test), l1 ≤ x1 ≤ u1.
Lp TwoColumns(double b0, double u1, double l1 = 0.0) {
  Eigen::MatrixXd a(1, 2);
  a << 1, 1;
  return MakeLp(a, Eigen::VectorXd::Constant(1, b0), Eigen::VectorXd::Zero(2), Eigen::Vector2d(-kInf, l1),
                Eigen::Vector2d(kInf, u1));
}

using testing::ExpectInvalidArgument;

TEST(ExactLpSession, LPX_010_ScaledBoundsAreExactRationals) {
  ExactLp lp(TwoColumns(1.0, kInf));
  lp.SetScaledBounds(0, 1.0, 1.0, 0.0, 3.0);  // x0 = 1/3 exactly: no double is 1/3
  const ExactLpResult r = lp.Solve();
  ASSERT_EQ(r.status, LpStatus::kOptimal) << r.BriefReport();
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(r.x[0], "1/3");
  EXPECT_EQ(r.x[1], "2/3");
  lp.SetScaledBounds(0, 0.5, 0.75, 0.25, 3.0);  // x0 ∈ [1/12, 1/6], maximized
  lp.SetObjective(Eigen::Vector2d(-1.0, 0.0));
  const ExactLpResult m = lp.Solve();
  ASSERT_EQ(m.status, LpStatus::kOptimal) << m.BriefReport();
  EXPECT_EQ(m.objective, "-1/6");
  EXPECT_EQ(m.x[0], "1/6");
  EXPECT_TRUE(m.certified);
}

TEST(ExactLpSession, LPX_010_InvalidBoundsNameTheField) {
  ExactLp lp(TwoColumns(1.0, kInf));
  ExpectInvalidArgument([&] { lp.SetScaledBounds(2, 0, 1, 0, 1); }, "j");
  ExpectInvalidArgument([&] { lp.SetScaledBounds(0, 0, 1, 0, 0); }, "scale");
  ExpectInvalidArgument([&] { lp.SetScaledBounds(0, 0, 1, 0, -1); }, "scale");
  ExpectInvalidArgument([&] { lp.SetScaledBounds(0, 0, 1, kInf, 1); }, "origin");
  ExpectInvalidArgument([&] { lp.SetScaledBounds(0, std::nan(""), 1, 0, 1); }, "lower");
  ExpectInvalidArgument([&] { lp.SetScaledBounds(0, kInf, kInf, 0, 1); }, "lower");
  ExpectInvalidArgument([&] { lp.SetScaledBounds(0, 0, -kInf, 0, 1); }, "upper");
  ExpectInvalidArgument([&] { lp.SetScaledBounds(0, 2, 1, 0, 1); }, "lower");
  ExpectInvalidArgument([&] { lp.SetObjective(Eigen::Vector3d::Zero()); }, "c");
  ExpectInvalidArgument([&] { lp.SetObjective(Eigen::Vector2d(kInf, 0)); }, "c");
  Lp bad = TwoColumns(1.0, kInf);
  bad.b[0] = std::nan("");
  ExpectInvalidArgument([&] { ExactLp broken(bad); }, "b");
  Simplex<double>::Options negative;
  negative.primal_feasibility_tolerance = -1.0;
  ExpectInvalidArgument([&] { ExactLp broken(TwoColumns(1.0, kInf), {}, negative); }, "floating_options");
  ExactLpOptions invalid;
  invalid.max_iterations = -1;
  ExactLp never(TwoColumns(1.0, kInf), invalid);
  EXPECT_EQ(never.Solve().status, LpStatus::kInvalidOptions);
}

// LPX-015: x0 + x1 = 1/3 with x1 = 0: the exact data hold 1/3, the twins fl(1/3); the answer is the
// exact LP's, where the converted double problem's is fl(1/3).
TEST(ExactLpSession, LPX_015_ExactDataThatNoDoubleRepresents) {
  const Lp rounded = TwoColumns(1.0 / 3.0, 0.0);
  internal::ExactLpData data{{}, rounded, CastLpProblem<long double>(rounded)};
  data.exact.A.resize(1, 2);
  data.exact.A << internal::Rational(1), internal::Rational(1);
  data.exact.b.resize(1);
  data.exact.b << internal::Rational(1) / internal::Rational(3);
  data.exact.c = internal::RationalVector::Zero(2);
  data.exact.lower.resize(2);
  data.exact.lower << internal::ToRational(-kInf), internal::Rational(0);
  data.exact.upper.resize(2);
  data.exact.upper << internal::ToRational(kInf), internal::Rational(0);
  ExactLp lp(data);
  lp.SetObjective(Eigen::Vector2d(1.0, 0.0));
  const ExactLpResult r = lp.Solve();
  ASSERT_EQ(r.status, LpStatus::kOptimal) << r.BriefReport();
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(r.x[0], "1/3");
  EXPECT_EQ(r.objective, "1/3");
  ExactLp converted(rounded);
  converted.SetObjective(Eigen::Vector2d(1.0, 0.0));
  const ExactLpResult c = converted.Solve();
  ASSERT_EQ(c.status, LpStatus::kOptimal) << c.BriefReport();
  EXPECT_NE(c.x[0], "1/3");
  EXPECT_EQ(c.x_value[0], 1.0 / 3.0);

  internal::ExactLpData wrong = data;
  wrong.exact.b.resize(2);
  ExpectInvalidArgument([&] { ExactLp broken(wrong); }, "data");
  wrong = data;
  wrong.extended.c.resize(3);
  ExpectInvalidArgument([&] { ExactLp broken(wrong); }, "data");
  wrong = data;
  wrong.floating.b[0] = std::nan("");
  ExpectInvalidArgument([&] { ExactLp broken(wrong); }, "b");
}

// fl(2/3) = 2·fl(1/3) and fl(1/3) < 1/3. With x0 + x1 = fl(2/3), x1 ≥ fl(1/3) and x0 fixed at
// 1/3 exactly, x1 = 2fl(1/3) − 1/3 < fl(1/3): exactly infeasible, while the rounded problem
// (x0 = fl(1/3), x1 = fl(1/3)) is feasible — the rounding the exact columns exist to avoid.
TEST(ExactLpSession, LPX_011_RoundedFeasibleButExactlyInfeasibleFallsBack) {
  ExactLp lp(TwoColumns(2.0 / 3.0, kInf, 1.0 / 3.0));
  lp.SetScaledBounds(0, 1.0, 1.0, 0.0, 3.0);
  const ExactLpResult r = lp.Solve();
  EXPECT_EQ(lp.floating_summary().status, LpStatus::kOptimal);
  EXPECT_EQ(r.status, LpStatus::kInfeasible) << r.BriefReport();
  EXPECT_TRUE(r.verified);
  EXPECT_TRUE(r.fallback_used);
  EXPECT_FALSE(r.certified);
  EXPECT_EQ(r.message.rfind("fallback:", 0), 0u) << r.message;
  // With x1 ≥ 0 it is exactly feasible, certified from the floating basis.
  ExactLp relaxed(TwoColumns(2.0 / 3.0, kInf));
  relaxed.SetScaledBounds(0, 1.0, 1.0, 0.0, 3.0);
  const ExactLpResult f = relaxed.Solve();
  ASSERT_EQ(f.status, LpStatus::kOptimal) << f.BriefReport();
  EXPECT_TRUE(f.certified);
  EXPECT_EQ(f.x[0], "1/3");
}

TEST(ExactLpSession, LPX_012_FloatingInfeasibilityIsCertifiedByItsFarkasVector) {
  ExactLp lp(TwoColumns(0.5, kInf));
  lp.SetScaledBounds(0, 2.0, 2.0, 0.0, 3.0);  // x0 = 2/3 > 1/2 with x1 ≥ 0
  const ExactLpResult r = lp.Solve();
  ASSERT_EQ(r.status, LpStatus::kInfeasible) << r.BriefReport();
  EXPECT_TRUE(r.certified);
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(r.farkas_gap.find('-'), std::string::npos) << r.farkas_gap;
}

// On random bounded LPs with unit scaling ExactLp reaches the cold exact solve's optimum, mostly
// certified; re-solving after an objective change reuses the floating basis.
TEST(ExactLpSession, LPX_011_RandomLpsAgreeWithTheExactSolve) {
  std::mt19937 rng(20261215);
  int optimal = 0, certified = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Lp p = testing::RandomBoundedLp(rng, 4 + trial % 5, 12 + trial % 17, trial % 7 != 0);
    ExactLp lp(p);
    for (Eigen::Index j = 0; j < p.cols(); ++j) lp.SetScaledBounds(j, p.lower[j], p.upper[j], 0.0, 1.0);
    const ExactLpResult r = lp.Solve();
    const ExactLpResult reference = SolveExact(p);
    ASSERT_EQ(r.status, reference.status) << trial << " " << r.BriefReport();
    EXPECT_TRUE(r.verified);
    EXPECT_NE(r.certified, r.fallback_used);
    if (r.status != LpStatus::kOptimal) continue;
    ++optimal;
    certified += r.certified ? 1 : 0;
    EXPECT_EQ(r.objective, reference.objective) << trial;
    Eigen::VectorXd c = -p.c;
    lp.SetObjective(c);
    const ExactLpResult flipped = lp.Solve();
    EXPECT_EQ(flipped.status, LpStatus::kOptimal);
    EXPECT_TRUE(lp.floating_summary().warm_start);
    Lp q = p;
    q.c = c;
    EXPECT_EQ(flipped.objective, SolveExact(q).objective) << trial;
  }
  EXPECT_GE(optimal, 20);
  EXPECT_GE(certified, optimal * 9 / 10);
}

}  // namespace
}  // namespace polystance
