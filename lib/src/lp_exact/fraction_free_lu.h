#pragma once
/// \file Fraction-free (Bareiss) factorization of an exact basis and its solves, over integers
/// with one common denominator (LPX-013). The basis factorization of Simplex<CGAL::Gmpq>
/// (LpScalarTraits<CGAL::Gmpq>::BasisFactor); private to the lp_exact module.
///
/// B (rational, m × m) is scaled column by column to the integer matrix M = B S, S = diag(s_k),
/// s_k the lcm of column k's denominators, and factorized by Bareiss elimination with row
/// pivoting, P M = L D⁻¹ U: every entry of L and U is a minor of P M and the pivots p_1 … p_m are
/// its leading principal minors (p_m = ±det M), so each elimination step divides exactly by the
/// previous pivot and no rational is ever normalized (no gcd). Rows an elimination step leaves
/// unchanged are scaled lazily: M⁽ᵀ⁾_ij = M⁽ᵗ⁾_ij · p_T / p_t for a row last touched at step t, one
/// multiplication and one exact division when the row is next used. A solve B x = v writes
/// v = V/δ (δ the lcm of v's denominators), runs the same elimination on V and back-substitutes
/// for Z = det(M)·M⁻¹V, an integer vector by Cramer's rule, so x = S Z/(det(M)·δ) costs one gcd per
/// entry, at the end. Bᵀy = c uses the transposed factors: N = Mᵀ Pᵀ has the Bareiss factors
/// L_N = Uᵀ, U_N = Lᵀ with the same pivots (its minors are those of P M transposed).

#include <gmp.h>

#include <CGAL/Gmpq.h>
#include <Eigen/Core>

#include <vector>

namespace polystance {
namespace internal {

class FractionFreeLu {
 public:
  using Index = Eigen::Index;
  using Q = CGAL::Gmpq;
  using QVector = Eigen::Matrix<Q, Eigen::Dynamic, 1>;
  using QMatrix = Eigen::Matrix<Q, Eigen::Dynamic, Eigen::Dynamic>;

  FractionFreeLu() = default;
  FractionFreeLu(const FractionFreeLu& other);
  FractionFreeLu& operator=(const FractionFreeLu& other);
  FractionFreeLu(FractionFreeLu&& other) noexcept;
  FractionFreeLu& operator=(FractionFreeLu&& other) noexcept;
  ~FractionFreeLu();

  /// Factorizes the m × m basis b (its columns in basis-position order; b is read only). Returns −1
  /// when b is nonsingular; otherwise the first position k whose column depends on columns 0…k−1,
  /// and then row_order()[k…m−1] are the rows no pivot was taken in (the factorization is invalid).
  /// Allocates only when m grows or an integer outgrows its limbs.
  Index Factorize(const QMatrix& b);
  /// row_order()[k]: the row of b whose pivot was taken at step k.
  const std::vector<Index>& row_order() const { return perm_; }
  /// v ← B⁻¹ v (v indexed by rows in, by basis positions out).
  void Solve(QVector& v);
  /// v ← B⁻ᵀ v (v indexed by basis positions in, by rows out). Keeps the result as integers over
  /// one denominator for ReducedCost.
  void SolveTransposed(QVector& v);

  /// The columns of A (compressed by column, as Simplex stores them), scaled to integers once.
  void SetColumns(const std::vector<Index>& col_start, const std::vector<Index>& row_index,
                  const std::vector<Q>& value);
  /// c − A_jᵀy exactly, y the result of the last SolveTransposed: Σ of integer products over the
  /// common denominator, one gcd (instead of one rational product and sum, with their gcds, per
  /// nonzero).
  Q ReducedCost(const Q& c, Index j);
  /// The sign (−1, 0, 1) of ReducedCost(c, j), without forming the rational.
  int ReducedCostSign(const Q& c, Index j);

 private:
  mpz_ptr A(Index i, Index j) { return &a_[static_cast<std::size_t>(i + j * m_)]; }
  void Reserve(Index m);
  void Clear();
  void CopyColumns(const FractionFreeLu& other);
  // t_ ← Σ_p column_value_p·y_row(p) over column j.
  void ColumnTimesY(Index j);
  // Raise *x from elimination level `from` to level `to` (x·p_to/p_from, exact).
  void Lift(mpz_ptr x, Index from, Index to);
  // The integers V = δ·v of *v and δ into u_ (u_[k] from v[rows[k]] when rows is set) and delta_,
  // times the column scales when scaled.
  void LoadRhs(const QVector& v, const std::vector<Index>* rows, bool scaled);
  // Forward elimination of u_ then back substitution into z_; transposed: with N = Mᵀ Pᵀ.
  void Eliminate(bool transposed);

  Index m_ = 0;
  std::vector<__mpz_struct> a_;      // m × m, column-major: L strictly below, U on and above
  std::vector<__mpz_struct> pivot_;  // m + 1: p_0 = 1, p_{k+1} the pivot of step k
  std::vector<__mpz_struct> scale_;  // m: column scales s_k
  std::vector<__mpz_struct> u_, z_;  // m: right-hand side, solution numerators
  std::vector<__mpz_struct> y_;      // m: last SolveTransposed, y_row = y_[row]/y_denominator_
  std::vector<__mpz_struct> column_value_, column_scale_;  // A_j = column_value_/column_scale_j
  std::vector<Index> column_start_, column_row_;
  std::vector<Index> perm_;          // row of b pivoted at each step
  std::vector<Index> level_;         // m: elimination level each row of a_ or u_ is stored at
  mpz_t delta_, t_, det_delta_, y_denominator_, scaled_;
  mpq_t out_;
  bool init_ = false;
};

}  // namespace internal
}  // namespace polystance
