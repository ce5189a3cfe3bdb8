// LPX-017: BasisCertifier says "exactly optimal" for a basis exactly when the exact simplex started
// from it stops at once with an optimum, and then gives the same exact values.

#include <gtest/gtest.h>

#include <random>

#include "lp_exact/basis_certifier.h"
#include "lp_exact/gmpq_lp_traits.h"
#include "polystance/testing/expect_invalid_argument.h"
#include "polystance/testing/lp_random.h"

namespace polystance {
namespace {

using internal::BasisCertifier;
using internal::ToRational;
using Q = CGAL::Gmpq;

LpProblem<Q> Exact(const LpProblem<double>& p) {
  LpProblem<Q> q;
  q.A.resize(p.rows(), p.cols());
  for (Eigen::Index j = 0; j < p.cols(); ++j)
    for (Eigen::Index i = 0; i < p.rows(); ++i) q.A(i, j) = ToRational(p.A(i, j));
  q.b.resize(p.rows());
  for (Eigen::Index i = 0; i < p.rows(); ++i) q.b[i] = ToRational(p.b[i]);
  q.c.resize(p.cols());
  q.lower.resize(p.cols());
  q.upper.resize(p.cols());
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    q.c[j] = ToRational(p.c[j]);
    q.lower[j] = ToRational(p.lower[j]);
    q.upper[j] = ToRational(p.upper[j]);
  }
  return q;
}

// The exact simplex's verdict on `basis`: optimal with no pivot and no repair.
bool SimplexCertifies(Simplex<Q>& exact, const LpBasis& basis, Simplex<Q>::Summary* s) {
  exact.SetBasis(basis);
  exact.Solve(s);
  return s->status == LpStatus::kOptimal && s->iterations == 0 && s->basis_repairs == 0;
}

TEST(BasisCertifier, LPX_017_AgreesWithTheExactSimplexOnFloatingAndPerturbedBases) {
  std::mt19937 rng(5);
  int certified = 0, refused = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 3 + trial % 6, n = m + 4 + trial % 7;
    const LpProblem<double> p = testing::RandomBoundedLp(rng, m, n);
    const Simplex<double>::Summary f = testing::SolveCold(p);
    if (f.status != LpStatus::kOptimal) continue;
    const LpProblem<Q> q = Exact(p);
    Simplex<Q> exact;
    exact.Load(q);
    BasisCertifier certifier(q);
    std::vector<LpBasis> bases{f.basis};
    // Perturbed: one basic variable swapped with a nonbasic one (often not optimal, or singular).
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int k = 0; k < 3; ++k) {
      LpBasis b = f.basis;
      int in = pick(rng), out = pick(rng);
      if (b.structural[in] == VariableStatus::kBasic || b.structural[out] != VariableStatus::kBasic) continue;
      b.structural[in] = VariableStatus::kBasic;
      b.structural[out] = VariableStatus::kAtUpper;
      bases.push_back(b);
    }
    for (const LpBasis& basis : bases) {
      Simplex<Q>::Summary s;
      const bool expected = SimplexCertifies(exact, basis, &s);
      ASSERT_EQ(certifier.Certify(basis), expected) << "trial " << trial;
      (expected ? certified : refused) += 1;
      if (!expected) continue;
      for (Eigen::Index j = 0; j < n; ++j) EXPECT_EQ(certifier.Value(j), s.x[j]) << "trial " << trial << " x_" << j;
    }
  }
  EXPECT_GE(certified, 30);
  EXPECT_GE(refused, 10);
}

TEST(BasisCertifier, LPX_017_ObjectiveChangesAndInputs) {
  std::mt19937 rng(9);
  const LpProblem<double> p = testing::RandomBoundedLp(rng, 4, 9);
  const LpProblem<Q> q = Exact(p);
  BasisCertifier certifier(q);
  const Simplex<double>::Summary f = testing::SolveCold(p);
  ASSERT_EQ(f.status, LpStatus::kOptimal);
  EXPECT_TRUE(certifier.Certify(f.basis));
  // The opposite objective: the minimizer's basis is then optimal only if the LP is flat.
  Eigen::Matrix<Q, Eigen::Dynamic, 1> c = -q.c;
  certifier.SetObjective(c);
  Simplex<Q> exact;
  exact.Load(q);
  exact.SetObjective(c);
  Simplex<Q>::Summary s;
  EXPECT_EQ(certifier.Certify(f.basis), SimplexCertifies(exact, f.basis, &s));
  testing::ExpectInvalidArgument([&] { certifier.SetObjective(Eigen::Matrix<Q, Eigen::Dynamic, 1>(3)); }, "c");
  LpBasis wrong = f.basis;
  wrong.artificial.pop_back();
  testing::ExpectInvalidArgument([&] { certifier.Certify(wrong); }, "basis");
  // Too many basic variables is not certified (not an error).
  LpBasis crowded = f.basis;
  for (auto& st : crowded.structural) st = VariableStatus::kBasic;
  EXPECT_FALSE(certifier.Certify(crowded));
}

}  // namespace
}  // namespace polystance
