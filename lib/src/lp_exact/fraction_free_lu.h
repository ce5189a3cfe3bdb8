#pragma once
/// \file Fraction-free (Bareiss) factorization of an exact basis and its solves, over integers
/// (LPX-013), block by block on bordered block-diagonal bases (LPX-016). The basis factorization
/// of Simplex<CGAL::Gmpq> (LpScalarTraits<CGAL::Gmpq>::BasisFactor); private to the lp_exact
/// module.
///
/// B (rational, m × m) is scaled column by column to the integer matrix M = B S, S = diag(s_k),
/// s_k the lcm of column k's denominators. Factorize finds the basis's bordered block-diagonal
/// form: the k densest columns (the border, k chosen by a cost model, often 0) are set aside, and
/// the rows fall into the connected components ("blocks") of the remaining columns. Block j has
/// r_j rows and n_j ≤ r_j columns; Σ(r_j − n_j) = k. Each block is factorized by its own Bareiss
/// elimination with Markowitz row pivoting, its border columns carried along: every entry is a
/// minor of that block only, each step divides exactly by the block's previous pivot
/// (`mpz_divexact`, no gcd), and the r_j − n_j rows without a pivot end as det(D_j)·(G − F D_j⁻¹E),
/// the block's rows of the Schur complement scaled by the block's determinant. The k Schur rows
/// of all blocks are then factorized by one more Bareiss elimination on the border columns. So the
/// integers grow with one block's size, not with m (the robust LP's bases are six 10-row blocks
/// joined by c' — a global elimination's pivots are products of all blocks' determinants).
/// Rows a step leaves unchanged are scaled lazily: x·P(T)/P(t) when next used (P the pivot
/// before a level, 1 at the start of a block).
///
/// B x = v: V = δ·v (δ the lcm of v's denominators) eliminated with the same steps; back
/// substitution gives Z_E = det(S̃)·X_E on the border, reduced to P_E/q by gcd(det(S̃), Z_E) (q is
/// the vertex's short denominator), and Y_j = det(D_j)·q·X_j in block j,
/// integers by Cramer's rule, so x costs one gcd per entry, at the end. Bᵀy = v: per block
/// ω_j = det(D_j)·D_j⁻ᵀ C_j (the transposed Bareiss factors of the block: Uᵀ and Lᵀ), the border
/// equations S̃ᵀŷ = C_E − Σ E_jᵀ D_j⁻ᵀ C_j, then y_j = D_j⁻ᵀ(C_j − F_jᵀ y_R) for the blocks whose
/// Schur rows have y_R ≠ 0. The duals stay as integers over one denominator per block.

#include <gmp.h>

#include <CGAL/Gmpq.h>
#include <Eigen/Core>

#include <vector>

namespace polystance {
namespace internal {

/// An owning mpz_t with value semantics (so the factorization's vectors copy and move).
class Integer {
 public:
  Integer() { mpz_init(v_); }
  Integer(const Integer& o) { mpz_init_set(v_, o.v_); }
  Integer(Integer&& o) noexcept {
    mpz_init(v_);
    mpz_swap(v_, o.v_);
  }
  Integer& operator=(const Integer& o) {
    mpz_set(v_, o.v_);
    return *this;
  }
  Integer& operator=(Integer&& o) noexcept {
    mpz_swap(v_, o.v_);
    return *this;
  }
  ~Integer() { mpz_clear(v_); }
  mpz_ptr get() { return v_; }
  mpz_srcptr get() const { return v_; }

 private:
  mpz_t v_;
};

/// An owning mpq_t with value semantics (the scratch rational of the solves).
class Fraction {
 public:
  Fraction() { mpq_init(v_); }
  Fraction(const Fraction& o) {
    mpq_init(v_);
    mpq_set(v_, o.v_);
  }
  Fraction(Fraction&& o) noexcept {
    mpq_init(v_);
    mpq_swap(v_, o.v_);
  }
  Fraction& operator=(const Fraction& o) {
    mpq_set(v_, o.v_);
    return *this;
  }
  Fraction& operator=(Fraction&& o) noexcept {
    mpq_swap(v_, o.v_);
    return *this;
  }
  ~Fraction() { mpq_clear(v_); }
  mpq_ptr get() { return v_; }

 private:
  mpq_t v_;
};

class FractionFreeLu {
 public:
  using Index = Eigen::Index;
  using Q = CGAL::Gmpq;
  using QVector = Eigen::Matrix<Q, Eigen::Dynamic, 1>;
  using QMatrix = Eigen::Matrix<Q, Eigen::Dynamic, Eigen::Dynamic>;

  /// Factorizes the m × m basis b (its columns in basis-position order; b is read only). Returns −1
  /// when b is nonsingular; otherwise the position of a column that depends on the columns
  /// eliminated before it, and then row_order()[pivots()…m−1] are the rows no pivot was taken in,
  /// those of that column's block first (the factorization is invalid). Allocates only when m
  /// grows or an integer outgrows its limbs.
  Index Factorize(const QMatrix& b);
  /// row_order()[s]: the row of b whose pivot was taken at elimination step s.
  const std::vector<Index>& row_order() const { return prow_; }
  /// The number of pivots taken by the last Factorize (m when it succeeded).
  Index pivots() const { return pivots_; }
  /// The blocks and border columns of the last Factorize (LPX-016): for tests and reports.
  Index blocks() const { return num_blocks_; }
  Index border_columns() const { return border_; }
  Index block_of_row(Index i) const { return block_of_row_[static_cast<std::size_t>(i)]; }
  /// v ← B⁻¹ v (v indexed by rows in, by basis positions out).
  void Solve(QVector& v);
  /// x = B⁻¹ v kept as integers over one denominator per block (no gcd); read it with
  /// SolutionValue and SolutionSign (LPX-017).
  void SolveKept(const QVector& v);
  /// x at a basis position of the last SolveKept (or Solve), canonical: one gcd.
  Q SolutionValue(Index position);
  /// sign(x_position − bound) for the last SolveKept, by integer products (no gcd).
  int SolutionSign(Index position, const Q& bound);
  /// v ← B⁻ᵀ v (v indexed by basis positions in, by rows out). Keeps the result as integers over
  /// one denominator per block for ReducedCost.
  void SolveTransposed(QVector& v);

  /// The columns of A (compressed by column, as Simplex stores them), scaled to integers once.
  void SetColumns(const std::vector<Index>& col_start, const std::vector<Index>& row_index,
                  const std::vector<Q>& value);
  /// c − A_jᵀy exactly, y the result of the last SolveTransposed: integer sums over each block's
  /// denominator, one gcd (instead of one rational product and sum, with their gcds, per nonzero).
  Q ReducedCost(const Q& c, Index j);
  /// The sign (−1, 0, 1) of ReducedCost(c, j), without forming the rational.
  int ReducedCostSign(const Q& c, Index j);

 private:
  // Entry (row i of b, elimination column s) of the factors.
  mpz_ptr A(Index i, Index s) { return a_[static_cast<std::size_t>(i + s * m_)].get(); }
  mpz_ptr Z(std::vector<Integer>& v, Index i) { return v[static_cast<std::size_t>(i)].get(); }
  void Reserve(Index m);
  // The bordered block-diagonal form of b's nonzero pattern; fills the chains. Returns the
  // position of a zero column (then nothing else is filled), else −1.
  Index FindBlocks(const QMatrix& b);
  // The pivot dividing entries stored at level l of a chain starting at step `begin`: P(l).
  mpz_srcptr Divisor(Index level, Index begin) const;
  // x ← x·P(to)/P(from), exact.
  void Lift(mpz_ptr x, Index from, Index to, Index begin);
  // One Bareiss update of a right-hand side entry: x ← (pivot·x − l·source)/divisor (1 if null).
  void Eliminate(mpz_ptr x, mpz_srcptr l, mpz_srcptr source, mpz_srcptr pivot, mpz_srcptr divisor);
  // Bareiss steps of chain c on a_; false when column `*dependent_step` has no pivot.
  bool EliminateChain(Index c, Index* dependent_step);
  // The steps of chain c applied to u_ (rows of the chain, pivot and non-pivot).
  void ForwardChain(Index c);
  // g (indexed by step, chain c's steps) ← det(D_c)·D_c⁻ᵀ g, with the transposed factors.
  void SolveChainTransposed(Index c, std::vector<Integer>& g);
  // v (by border step) / det in lowest common terms: both divided by gcd(det, v_E).
  void ReduceBorder(std::vector<Integer>& v, mpz_ptr det);
  // LPX-001's double filter on c − A_jᵀy: its sign when the estimate proves it, else 2.
  int EstimatedReducedCostSign(const Q& c, Index j) const;
  // t ← Σ_p column_value_p·y_row(p) over block b's rows of column j, in ColumnTimesY.
  void ColumnTimesY(Index j);
  // Fills the row order after a dependent step of chain c and returns the column's position.
  Index Dependent(Index c, Index step);

  Index m_ = 0;
  Index pivots_ = 0, num_blocks_ = 0, border_ = 0;
  std::vector<Integer> a_;        // m × m: (row, elimination column), L below the pivots, U above
  std::vector<Integer> original_; // the entries of M by elimination column (pattern_start_/pattern_row_)
  std::vector<Integer> piv_;      // m: the pivot of each step
  std::vector<Integer> scale_;    // m: column scales, by elimination column
  std::vector<Integer> u_;        // m, by row: right-hand side being eliminated
  std::vector<Integer> z_;        // m, by step: solution numerators (kept for SolutionValue)
  std::vector<Integer> c_;        // m, by step: SolveTransposed's right-hand side
  std::vector<Integer> g_, w_;    // m, by step: transposed chain solves
  std::vector<Integer> y_;        // m, by row: last SolveTransposed, y_row = y_[row]/y_den_[block]
  std::vector<Integer> y_den_;    // per block (> 0)
  std::vector<Integer> column_value_, column_scale_;  // A_j = column_value_/column_scale_j
  std::vector<Integer> sums_;     // per block: ColumnTimesY's partial sums
  std::vector<Index> column_start_, column_row_;
  // Structure of the last Factorize.
  std::vector<Index> pattern_start_, pattern_row_;  // nonzero rows of b by basis position
  std::vector<Index> count_, order_, parent_, size_, root_block_;
  std::vector<Index> col_block_;   // by basis position: its block, −1 on the border
  std::vector<Index> step_of_position_, chain_of_step_;
  std::vector<Integer> chain_den_; // per chain: the denominator of the last solve's x (> 0)
  std::vector<double> approx_value_, approx_y_;  // double images of A's columns and of y
  std::vector<Index> step_of_row_; // by row: the step it was pivoted at
  std::vector<Index> cursor_;      // per block: FindBlocks' fill positions
  std::vector<Index> stamp_;       // per row: FindBlocks' visit marks
  std::vector<Index> greedy_;      // FindBlocks' second order of the columns
  std::vector<char> mark_;         // per block: ColumnTimesY's touched flags
  std::vector<Index> ecol_;        // elimination column s → basis position
  std::vector<Index> prow_;        // step s → pivot row; then the unpivoted rows
  std::vector<Index> level_;       // by row: the level its entries (or u_) are stored at
  std::vector<Index> glevel_;      // by step: level of g_ in SolveChainTransposed
  std::vector<Index> block_of_row_;
  std::vector<Index> chain_step_begin_, chain_step_end_;  // per chain: steps [begin, end)
  std::vector<Index> chain_row_begin_, chain_row_end_;    // per chain: rows_[begin, end)
  std::vector<Index> rows_;        // per chain: pivot rows in step order, then the others
  std::vector<Index> touched_;     // blocks of ColumnTimesY
  std::vector<char> y_block_nonzero_;
  Integer delta_, t_, t2_, det_, den_, scaled_;
  Fraction out_;
};

}  // namespace internal
}  // namespace polystance
