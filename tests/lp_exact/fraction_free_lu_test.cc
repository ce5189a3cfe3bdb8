// LPX-013: the fraction-free (Bareiss) basis factorization of Simplex<CGAL::Gmpq>. Every solve is
// checked by its exact residual (B x = v, Bᵀy = v with no tolerance), on random sparse and
// block-angular rational bases like the robust LP's, and singular bases report the dependent column.

#include <gtest/gtest.h>

#include <random>

#include "lp_exact/fraction_free_lu.h"

namespace polystance {
namespace {

using internal::FractionFreeLu;
using Q = FractionFreeLu::Q;
using QVector = FractionFreeLu::QVector;
using QMatrix = FractionFreeLu::QMatrix;

// A double (dyadic rational) of random magnitude, as the converted LP data are; every fifth a
// general rational (as scaled bounds are).
Q RandomEntry(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30), small(1, 1000);
  if (small(rng) % 5 == 0) return Q(small(rng) - 500) / Q(small(rng));
  return Q(std::ldexp(unit(rng), exponent(rng)));
}

// m × m with `blocks` diagonal blocks and `coupling` dense columns at the end (block-angular), or
// uniformly sparse when blocks = 1; rows permuted so pivoting is needed.
QMatrix RandomBasis(std::mt19937& rng, int m, int blocks, int coupling, double density) {
  QMatrix b = QMatrix::Constant(m, m, Q(0));
  std::bernoulli_distribution keep(density);
  const int inner = m - coupling;
  for (int j = 0; j < inner; ++j) {
    const int block = j * blocks / inner;
    const int first = block * m / blocks, last = (block + 1) * m / blocks;
    for (int i = first; i < last; ++i)
      if (keep(rng)) b(i, j) = RandomEntry(rng);
    if (last > first) b(first + j % (last - first), j) = RandomEntry(rng);
  }
  for (int j = inner; j < m; ++j)
    for (int i = 0; i < m; ++i)
      if (keep(rng)) b(i, j) = RandomEntry(rng);
  std::vector<int> order(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) order[static_cast<std::size_t>(i)] = i;
  std::shuffle(order.begin(), order.end(), rng);
  QMatrix shuffled(m, m);
  for (int i = 0; i < m; ++i) shuffled.row(i) = b.row(order[static_cast<std::size_t>(i)]);
  return shuffled;
}

QVector RandomVector(std::mt19937& rng, int m) {
  QVector v(m);
  std::bernoulli_distribution zero(0.3);
  for (int i = 0; i < m; ++i) v[i] = zero(rng) ? Q(0) : RandomEntry(rng);
  return v;
}

QVector Times(const QMatrix& b, const QVector& x) {
  QVector r = QVector::Constant(b.rows(), Q(0));
  for (Eigen::Index i = 0; i < b.rows(); ++i)
    for (Eigen::Index j = 0; j < b.cols(); ++j)
      if (b(i, j) != Q(0) && x[j] != Q(0)) r[i] += b(i, j) * x[j];
  return r;
}

TEST(FractionFreeLu, LPX_013_SolvesAreExactOnRandomBases) {
  std::mt19937 rng(13);
  FractionFreeLu lu;
  int nonsingular = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 1 + trial % 24;
    const int blocks = trial % 3 == 0 ? 1 : 1 + trial % 4;
    const int coupling = std::min(m / 4, 3);
    QMatrix b = RandomBasis(rng, m, std::min(blocks, m), coupling, trial % 2 == 0 ? 0.9 : 0.5);
    // Keep it nonsingular (as a basis is): a nonzero diagonal in the unshuffled sense is not
    // guaranteed, so skip the singular draws (checked by the factorization itself below).
    if (lu.Factorize(b) >= 0) continue;
    ++nonsingular;
    for (int rhs = 0; rhs < 3; ++rhs) {
      const QVector v = RandomVector(rng, m);
      QVector x = v;
      lu.Solve(x);
      EXPECT_EQ(Times(b, x), v) << "trial " << trial << ": B x != v";
      QVector y = v;
      lu.SolveTransposed(y);
      EXPECT_EQ(Times(b.transpose(), y), v) << "trial " << trial << ": B^T y != v";
    }
  }
  EXPECT_GE(nonsingular, 20);
}

TEST(FractionFreeLu, LPX_013_ReducedCostsOverTheDualsCommonDenominator) {
  std::mt19937 rng(21);
  FractionFreeLu lu;
  const int m = 12, n = 30;
  // A sparse m × n, compressed by column as Simplex stores it.
  std::vector<Eigen::Index> start{0}, row;
  std::vector<Q> value;
  std::bernoulli_distribution keep(0.35);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i)
      if (keep(rng) || j == 0) {
        row.push_back(i);
        value.push_back(RandomEntry(rng));
      }
    start.push_back(static_cast<Eigen::Index>(row.size()));
  }
  lu.SetColumns(start, row, value);
  int checked = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const QMatrix b = RandomBasis(rng, m, 3, 2, 0.8);
    if (lu.Factorize(b) >= 0) continue;
    QVector y = RandomVector(rng, m);
    lu.SolveTransposed(y);
    for (int j = 0; j < n; ++j) {
      Q c = trial % 3 == 0 ? Q(0) : RandomEntry(rng);
      Q d = c;
      for (Eigen::Index p = start[static_cast<std::size_t>(j)]; p < start[static_cast<std::size_t>(j) + 1]; ++p)
        d -= value[static_cast<std::size_t>(p)] * y[row[static_cast<std::size_t>(p)]];
      if (j == 1) {  // a column exactly priced out: d = 0 must give sign 0
        c += -d;
        d = Q(0);
      }
      EXPECT_EQ(lu.ReducedCost(c, j), d) << "trial " << trial << " column " << j;
      EXPECT_EQ(lu.ReducedCostSign(c, j), CGAL::sign(d)) << "trial " << trial << " column " << j;
      ++checked;
    }
  }
  EXPECT_GE(checked, 5 * n);
}

TEST(FractionFreeLu, LPX_013_ReportsTheFirstDependentColumn) {
  std::mt19937 rng(7);
  const int m = 6;
  QMatrix b(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) b(i, j) = RandomEntry(rng);
  b.col(3) = b.col(0) * Q(3) - b.col(2) / Q(7);  // column 3 depends on 0 and 2
  FractionFreeLu lu;
  EXPECT_EQ(lu.Factorize(b), 3);
  // The rows left without a pivot at step 3: a permutation's tail, each row exactly once.
  std::vector<int> seen(m, 0);
  for (int k = 0; k < m; ++k) ++seen[static_cast<std::size_t>(lu.row_order()[static_cast<std::size_t>(k)])];
  for (int i = 0; i < m; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], 1);
  // The same factor object serves a nonsingular basis next (its storage is reused).
  b.col(3) = b.col(3) + b.col(5) * Q(1, 3) + b.col(1);
  b.col(3)[0] += Q(1);
  const Eigen::Index k = lu.Factorize(b);
  if (k < 0) {
    const QVector v = RandomVector(rng, m);
    QVector x = v;
    lu.Solve(x);
    EXPECT_EQ(Times(b, x), v);
  }
}

TEST(FractionFreeLu, LPX_013_IdentityAndPermutation) {
  const int m = 5;
  QMatrix p = QMatrix::Constant(m, m, Q(0));
  const int image[m] = {3, 0, 4, 1, 2};
  for (int j = 0; j < m; ++j) p(image[j], j) = Q(1, 4);  // a scaled permutation matrix
  FractionFreeLu lu;
  ASSERT_EQ(lu.Factorize(p), -1);
  QVector v(m);
  for (int i = 0; i < m; ++i) v[i] = Q(i + 1, 3);
  QVector x = v;
  lu.Solve(x);
  for (int j = 0; j < m; ++j) EXPECT_EQ(x[j], Q(4) * v[image[j]]);
  QVector y = v;
  lu.SolveTransposed(y);
  EXPECT_EQ(Times(p.transpose(), y), v);
  // A copy solves with the same factors; a moved-to object takes them over.
  FractionFreeLu copy = lu;
  QVector xc = v;
  copy.Solve(xc);
  EXPECT_EQ(xc, x);
  FractionFreeLu moved = std::move(copy);
  QVector xm = v;
  moved.Solve(xm);
  EXPECT_EQ(xm, x);
  QVector zero = QVector::Constant(m, Q(0));
  lu.Solve(zero);
  for (int j = 0; j < m; ++j) EXPECT_EQ(zero[j], Q(0));
}

}  // namespace
}  // namespace polystance
