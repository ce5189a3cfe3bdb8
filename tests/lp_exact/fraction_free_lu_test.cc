// LPX-013: the fraction-free (Bareiss) basis factorization of Simplex<CGAL::Gmpq>. Every solve is
// checked by its exact residual (B x = v, Bᵀy = v with no tolerance), on random sparse and
// block-angular rational bases like the robust LP's, and singular bases report the dependent column.

#include <gtest/gtest.h>

#include <algorithm>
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


// The robust LP's shape (STB-003): per G vertex j, 6 Newton–Euler rows and one force-bound row per
// point (all NE rows first, then the bound rows); c' (3 columns) enters the moment rows of every
// vertex, each generator column its vertex's 6 rows and its point's bound row, each slack one
// bound row. Columns: c' first, then generators, then slacks.
struct RobustShape {
  QMatrix a;
  std::vector<std::vector<int>> block_columns;  // per vertex: its generator and slack columns
};

RobustShape RobustShapedMatrix(std::mt19937& rng, int vertices, int points, int generators) {
  const int rows = vertices * (6 + points);
  const int cols = 3 + vertices * points * (generators + 1);
  RobustShape r;
  r.a = QMatrix::Constant(rows, cols, Q(0));
  r.block_columns.resize(static_cast<std::size_t>(vertices));
  int col = 3;
  for (int j = 0; j < vertices; ++j) {
    const int moment = 6 * j + 3;
    r.a(moment + 1, 0) = RandomEntry(rng), r.a(moment + 2, 0) = RandomEntry(rng);
    r.a(moment, 1) = RandomEntry(rng), r.a(moment + 2, 1) = RandomEntry(rng);
    r.a(moment, 2) = RandomEntry(rng), r.a(moment + 1, 2) = RandomEntry(rng);
    for (int i = 0; i < points; ++i) {
      const int bound = 6 * vertices + j * points + i;
      for (int g = 0; g < generators; ++g, ++col) {
        for (int k = 0; k < 6; ++k) r.a(6 * j + k, col) = RandomEntry(rng);
        r.a(bound, col) = Q(1);
        r.block_columns[static_cast<std::size_t>(j)].push_back(col);
      }
      r.a(bound, col) = Q(-1);
      r.block_columns[static_cast<std::size_t>(j)].push_back(col++);
    }
  }
  return r;
}

// A basis of the robust shape: c' and 6 + points columns per vertex, one fewer in three of them
// (so three blocks have a row of the Schur complement), in random order. Returns the A columns.
std::vector<int> RobustShapedBasis(std::mt19937& rng, const RobustShape& shape) {
  std::vector<int> basis{0, 1, 2};
  const int per_block = static_cast<int>(shape.a.rows()) / static_cast<int>(shape.block_columns.size());
  for (std::size_t j = 0; j < shape.block_columns.size(); ++j) {
    std::vector<int> candidates = shape.block_columns[j];
    std::shuffle(candidates.begin(), candidates.end(), rng);
    const int take = per_block - (j < 3 ? 1 : 0);
    basis.insert(basis.end(), candidates.begin(), candidates.begin() + take);
  }
  std::shuffle(basis.begin(), basis.end(), rng);
  return basis;
}

QMatrix Columns(const QMatrix& a, const std::vector<int>& columns) {
  QMatrix b(a.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k) b.col(static_cast<Eigen::Index>(k)) = a.col(columns[k]);
  return b;
}

// Replace the reported dependent column by the unit column of an unpivoted row not yet in b (as
// Simplex repairs a basis, LP-011) until the factorization succeeds; returns the repairs.
int RepairUntilNonsingular(FractionFreeLu& lu, QMatrix& b) {
  const Eigen::Index m = b.rows();
  for (int repairs = 0; repairs <= m; ++repairs) {
    const Eigen::Index k = lu.Factorize(b);
    if (k < 0) return repairs;
    EXPECT_LT(lu.pivots(), m);
    std::vector<int> seen(static_cast<std::size_t>(m), 0);
    for (Eigen::Index s = 0; s < m; ++s) ++seen[static_cast<std::size_t>(lu.row_order()[static_cast<std::size_t>(s)])];
    for (Eigen::Index i = 0; i < m; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], 1) << "row order is a permutation";
    Eigen::Index row = -1;
    for (Eigen::Index s = lu.pivots(); s < m && row < 0; ++s) {
      const Eigen::Index r = lu.row_order()[static_cast<std::size_t>(s)];
      bool present = false;
      for (Eigen::Index c = 0; c < m && !present; ++c) {
        if (c == k || b(r, c) != Q(1)) continue;
        present = true;
        for (Eigen::Index i = 0; i < m && present; ++i) present = i == r || b(i, c) == Q(0);
      }
      if (!present) row = r;
    }
    if (row < 0) return -1;
    b.col(k).setConstant(Q(0));
    b(row, k) = Q(1);
  }
  return -1;
}

TEST(FractionFreeLu, LPX_016_RobustShapedBasesFactorizeBlockByBlock) {
  std::mt19937 rng(41);
  const RobustShape shape = RobustShapedMatrix(rng, 6, 4, 3);
  const Eigen::Index m = shape.a.rows(), n = shape.a.cols();
  std::vector<Eigen::Index> start{0}, row;
  std::vector<Q> value;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < m; ++i)
      if (shape.a(i, j) != Q(0)) {
        row.push_back(i);
        value.push_back(shape.a(i, j));
      }
    start.push_back(static_cast<Eigen::Index>(row.size()));
  }
  FractionFreeLu lu;
  lu.SetColumns(start, row, value);
  int nonsingular = 0, multi_block_columns = 0;
  for (int trial = 0; trial < 40 && nonsingular < 8; ++trial) {
    const std::vector<int> basis = RobustShapedBasis(rng, shape);
    const QMatrix b = Columns(shape.a, basis);
    if (lu.Factorize(b) >= 0) continue;
    ++nonsingular;
    // c' is the border; the vertices (or finer pieces of them) are the blocks.
    EXPECT_EQ(lu.border_columns(), 3) << "trial " << trial;
    EXPECT_GE(lu.blocks(), 6) << "trial " << trial;
    for (int rhs = 0; rhs < 2; ++rhs) {
      const QVector v = RandomVector(rng, static_cast<int>(m));
      QVector x = v;
      lu.Solve(x);
      EXPECT_EQ(Times(b, x), v) << "trial " << trial << ": B x != v";
      // Costs on c' only (the support LP) and on every basic column.
      QVector c = rhs == 0 ? QVector::Constant(m, Q(0)) : RandomVector(rng, static_cast<int>(m));
      if (rhs == 0)
        for (Eigen::Index k = 0; k < m; ++k)
          if (basis[static_cast<std::size_t>(k)] < 3) c[k] = RandomEntry(rng);
      QVector y = c;
      lu.SolveTransposed(y);
      EXPECT_EQ(Times(b.transpose(), y), c) << "trial " << trial << ": B^T y != c";
      for (Eigen::Index j = 0; j < n; ++j) {
        const Q cost = j % 4 == 0 ? Q(0) : RandomEntry(rng);
        Q d = cost;
        for (Eigen::Index i = 0; i < m; ++i)
          if (shape.a(i, j) != Q(0)) d -= shape.a(i, j) * y[i];
        EXPECT_EQ(lu.ReducedCost(cost, j), d) << "trial " << trial << " column " << j;
        EXPECT_EQ(lu.ReducedCostSign(cost, j), CGAL::sign(d)) << "trial " << trial << " column " << j;
      }
    }
    // Columns whose rows lie in two blocks of this basis (a generator whose bound row is its own
    // block): their reduced costs above combined two denominators.
    for (Eigen::Index j = 3; j < n; ++j) {
      Eigen::Index first_block = -1;
      bool several = false;
      for (Eigen::Index i = 0; i < m; ++i) {
        if (shape.a(i, j) == Q(0)) continue;
        if (first_block < 0) first_block = lu.block_of_row(i);
        several = several || lu.block_of_row(i) != first_block;
      }
      if (several) ++multi_block_columns;
    }
  }
  EXPECT_GE(nonsingular, 5);
  EXPECT_GT(multi_block_columns, 0);
}

TEST(FractionFreeLu, LPX_016_DependentColumnsInABlockAndInTheBorderAreRepaired) {
  std::mt19937 rng(43);
  const RobustShape shape = RobustShapedMatrix(rng, 6, 4, 3);
  const Eigen::Index m = shape.a.rows();
  FractionFreeLu lu;
  int checked = 0;
  for (int trial = 0; trial < 40 && checked < 6; ++trial) {
    const std::vector<int> basis = RobustShapedBasis(rng, shape);
    QMatrix b = Columns(shape.a, basis);
    if (lu.Factorize(b) >= 0) continue;
    // Make one block column a combination of two others of its block, or c'_z one of c'_x, c'_y.
    Eigen::Index target = -1, first = -1, second = -1;
    if (checked % 2 == 0) {
      for (Eigen::Index k = 0; k < m; ++k) {
        const int col = basis[static_cast<std::size_t>(k)];
        if (col < 3 || std::find(shape.block_columns[0].begin(), shape.block_columns[0].end(), col) ==
                           shape.block_columns[0].end())
          continue;
        (first < 0 ? first : second < 0 ? second : target) = k;
      }
    } else {
      for (Eigen::Index k = 0; k < m; ++k) {
        const int col = basis[static_cast<std::size_t>(k)];
        if (col == 0) first = k;
        if (col == 1) second = k;
        if (col == 2) target = k;
      }
    }
    ASSERT_GE(target, 0);
    b.col(target) = b.col(first) * Q(2, 3) - b.col(second) * Q(5);
    EXPECT_GE(lu.Factorize(b), 0) << "trial " << trial << ": singular basis not reported";
    const int repairs = RepairUntilNonsingular(lu, b);
    EXPECT_GE(repairs, 1) << "trial " << trial;
    ASSERT_LT(lu.Factorize(b), 0) << "trial " << trial;
    const QVector v = RandomVector(rng, static_cast<int>(m));
    QVector x = v;
    lu.Solve(x);
    EXPECT_EQ(Times(b, x), v) << "trial " << trial;
    QVector y = v;
    lu.SolveTransposed(y);
    EXPECT_EQ(Times(b.transpose(), y), v) << "trial " << trial;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

}  // namespace
}  // namespace polystance
