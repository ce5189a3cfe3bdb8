#pragma once
/// \file Template definitions of Simplex<Scalar>. Included by the translation unit that
/// instantiates a number type (lib/src/lp/simplex.cc for double, simplex_long_double.cc for long
/// double).

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "polystance/lp/certificates.h"
#include "polystance/lp/simplex.h"

namespace polystance {

template <class Scalar>
bool Simplex<Scalar>::Options::Validate(std::string* why) const {
  auto bad = [why](const char* reason) {
    if (why) *why = reason;
    return false;
  };
  auto tolerance_ok = [](const Scalar& t) { return !Traits::IsNan(t) && t >= Scalar(0) && t < Scalar(1); };
  if (!tolerance_ok(primal_feasibility_tolerance)) return bad("primal_feasibility_tolerance: must be in [0, 1)");
  if (!tolerance_ok(optimality_tolerance)) return bad("optimality_tolerance: must be in [0, 1)");
  if (!tolerance_ok(phase1_tolerance)) return bad("phase1_tolerance: must be in [0, 1)");
  if (!tolerance_ok(pivot_tolerance)) return bad("pivot_tolerance: must be in [0, 1)");
  if (!tolerance_ok(singular_tolerance)) return bad("singular_tolerance: must be in [0, 1)");
  if (!tolerance_ok(residual_tolerance)) return bad("residual_tolerance: must be in [0, 1)");
  if (!tolerance_ok(pivot_agreement_tolerance)) return bad("pivot_agreement_tolerance: must be in [0, 1)");
  if (!tolerance_ok(degenerate_step_tolerance)) return bad("degenerate_step_tolerance: must be in [0, 1)");
  if (refactor_interval < 1 || refactor_interval > 100000) return bad("refactor_interval: must be in [1, 100000]");
  if (residual_check_interval < 1) return bad("residual_check_interval: must be >= 1");
  if (degenerate_pivots_before_bland < 1) return bad("degenerate_pivots_before_bland: must be >= 1");
  if (max_iterations < 0) return bad("max_iterations: must be >= 0");
  if (why) why->clear();
  return true;
}

template <class Scalar>
void Simplex<Scalar>::Load(const LpProblem<Scalar>& problem) {
  problem.CheckContract();
  problem_ = problem;
  m_ = problem.rows();
  n_ = problem.cols();
  total_ = n_ + m_;
  lower_.resize(total_);
  upper_.resize(total_);
  cost_.resize(total_);
  for (Index j = 0; j < n_; ++j) {
    lower_[j] = problem.lower[j];
    upper_[j] = problem.upper[j];
    cost_[j] = problem.c[j];
  }
  for (Index j = n_; j < total_; ++j) lower_[j] = upper_[j] = cost_[j] = Scalar(0);
  // Row equilibration R = diag(2^−e_i), max_j |(RA)_ij| ∈ [1/√2, √2): exact in binary floating
  // point, so it changes no solution, only which tolerances bite (LP-003).
  a_ = problem.A;
  b_ = problem.b;
  row_scale_.resize(m_);
  for (Index i = 0; i < m_; ++i) {
    Scalar row_max(0);
    for (Index j = 0; j < n_; ++j) row_max = std::max(row_max, Traits::Abs(a_(i, j)));
    row_scale_[i] = Traits::RowScale(row_max);
    if (row_scale_[i] == Scalar(1)) continue;  // always for an exact type: no row is touched
    a_.row(i) *= row_scale_[i];
    b_[i] *= row_scale_[i];
  }
  col_start_.assign(n_ + 1, 0);
  row_index_.clear();
  value_.clear();
  for (Index j = 0; j < n_; ++j) {
    for (Index i = 0; i < m_; ++i)
      if (a_(i, j) != Scalar(0)) {
        row_index_.push_back(i);
        value_.push_back(a_(i, j));
      }
    col_start_[j + 1] = static_cast<Index>(row_index_.size());
  }
  // Dense pricing (PriceAll) pays for every entry of A but vectorizes; by column it pays only for
  // the nonzeros, about three times as much each. A third of the entries nonzero is the break-even.
  dense_pricing_ = !Traits::kExact && 3 * static_cast<Index>(value_.size()) >= m_ * n_;
  // Rounding floor of a computed d_j (LP-010): fl(c_j − Σ_i a_ij y_i) over k_j nonzeros is within
  // (k_j + 1)·ε·(|c_j| + Σ_i |a_ij||y_i|) ≤ (k_j + 1)·ε·(|c_j| + ‖y‖∞·‖A_j‖₁) of the exact value
  // for the computed y (ε = Traits::Epsilon(), 2⁻⁵² for double); a smaller |d_j| is noise and must
  // not enter (pricing it cycles, RPH-005).
  if constexpr (!Traits::kExact) {
    constexpr double eps = Traits::Epsilon();
    rounding_cost_.assign(total_, 2.0 * eps);  // artificial: d_j = c_j − y_i, one operation
    rounding_y_.assign(total_, 2.0 * eps);
    for (Index j = 0; j < n_; ++j) {
      double column = 0.0;
      for (Index p = col_start_[j]; p < col_start_[j + 1]; ++p) column += Traits::ToDouble(Traits::Abs(value_[p]));
      rounding_cost_[j] = static_cast<double>(col_start_[j + 1] - col_start_[j] + 1) * eps;
      rounding_y_[j] = rounding_cost_[j] * column;
    }
  }
  if (dense_pricing_) {
    a_rows_ = a_;
    nonzero_rows_.assign(m_, 0);
  } else {
    a_rows_.resize(0, 0);
    nonzero_rows_.clear();
  }
  x_ = Vector::Zero(total_);
  status_.assign(total_, VariableStatus::kAtLower);
  basic_.assign(m_, 0);
  position_.assign(total_, -1);
  lu_.resize(m_, m_);
  perm_.assign(m_, 0);
  eta_alpha_.resize(m_, options_.refactor_interval > 0 ? options_.refactor_interval : 1);
  eta_row_.assign(eta_alpha_.cols(), 0);
  eta_count_ = 0;
  y_.resize(m_);
  d_ = Vector::Zero(total_);
  devex_weight_ = Vector::Ones(total_);
  alpha_.resize(m_);
  rho_.resize(m_);
  rhs_.resize(m_);
  work_.resize(m_);
  basic_cost_.resize(m_);
  col_scale_.resize(m_);
  if constexpr (kOwnFactor) basis_factor_.SetColumns(col_start_, row_index_, value_);
  factor_holds_y_ = false;
  if constexpr (Traits::kExact) {
    approx_value_.resize(value_.size());
    for (std::size_t p = 0; p < value_.size(); ++p) approx_value_[p] = Traits::ToDouble(value_[p]);
    approx_cost_.resize(total_);
    for (Index j = 0; j < total_; ++j) approx_cost_[j] = Traits::ToDouble(cost_[j]);
    approx_y_.assign(m_, 0.0);
  }
  b_norm_ = c_norm_ = Scalar(0);
  for (Index i = 0; i < m_; ++i) b_norm_ = std::max(b_norm_, Traits::Abs(b_[i]));
  for (Index j = 0; j < n_; ++j) c_norm_ = std::max(c_norm_, Traits::Abs(problem.c[j]));
  has_problem_ = true;
  has_basis_ = false;
  factor_valid_ = false;
}

template <class Scalar>
void Simplex<Scalar>::SetObjective(const Vector& c) {
  if (!has_problem_) throw std::invalid_argument("problem: Simplex::Load was not called");
  if (c.size() != n_) throw std::invalid_argument("c: must have " + std::to_string(n_) + " entries");
  for (Index j = 0; j < n_; ++j)
    if (!Traits::IsFinite(c[j])) throw std::invalid_argument("c: entry " + std::to_string(j) + " is not finite");
  problem_.c = c;
  c_norm_ = Scalar(0);
  for (Index j = 0; j < n_; ++j) {
    cost_[j] = c[j];
    c_norm_ = std::max(c_norm_, Traits::Abs(c[j]));
    if constexpr (Traits::kExact) approx_cost_[j] = Traits::ToDouble(c[j]);
  }
}

template <class Scalar>
void Simplex<Scalar>::SetVariableBounds(Index j, const Scalar& lower, const Scalar& upper) {
  if (!has_problem_) throw std::invalid_argument("problem: Simplex::Load was not called");
  if (j < 0 || j >= n_) throw std::invalid_argument("j: must be in [0, " + std::to_string(n_) + ")");
  if (Traits::IsNan(lower) || (!Traits::IsFinite(lower) && lower > Scalar(0)))
    throw std::invalid_argument("lower: must be finite or -inf");
  if (Traits::IsNan(upper) || (!Traits::IsFinite(upper) && upper < Scalar(0)))
    throw std::invalid_argument("upper: must be finite or +inf");
  if (lower > upper) throw std::invalid_argument("lower: exceeds upper");
  problem_.lower[j] = lower_[j] = lower;
  problem_.upper[j] = upper_[j] = upper;
  if (has_basis_ && status_[j] != VariableStatus::kBasic) {
    if (status_[j] == VariableStatus::kAtUpper && HasUpper(j)) {
      x_[j] = upper_[j];
    } else {
      PlaceNonbasic(j);
    }
  }
}

template <class Scalar>
void Simplex<Scalar>::SetBasis(const LpBasis& basis) {
  if (!has_problem_) throw std::invalid_argument("problem: Simplex::Load was not called");
  if (static_cast<Index>(basis.structural.size()) != n_ || static_cast<Index>(basis.artificial.size()) != m_)
    throw std::invalid_argument("basis: needs " + std::to_string(n_) + " structural and " + std::to_string(m_) +
                                " artificial statuses");
  Index basic_count = 0;
  for (Index j = 0; j < total_; ++j) {
    const VariableStatus st = j < n_ ? basis.structural[j] : basis.artificial[j - n_];
    if (st == VariableStatus::kBasic) {
      ++basic_count;
    } else if (j < n_) {
      if (st == VariableStatus::kAtLower && !HasLower(j))
        throw std::invalid_argument("basis: structural " + std::to_string(j) + " at an infinite lower bound");
      if (st == VariableStatus::kAtUpper && !HasUpper(j))
        throw std::invalid_argument("basis: structural " + std::to_string(j) + " at an infinite upper bound");
      if (st == VariableStatus::kFree && (HasLower(j) || HasUpper(j)))
        throw std::invalid_argument("basis: structural " + std::to_string(j) + " is free but has a finite bound");
    } else if (st == VariableStatus::kFree) {
      throw std::invalid_argument("basis: an artificial variable cannot be free");
    }
  }
  if (basic_count != m_)
    throw std::invalid_argument("basis: has " + std::to_string(basic_count) + " basic variables, needs " +
                                std::to_string(m_));
  Index k = 0;
  for (Index j = 0; j < total_; ++j) {
    const VariableStatus st = j < n_ ? basis.structural[j] : basis.artificial[j - n_];
    status_[j] = st;
    position_[j] = -1;
    switch (st) {
      case VariableStatus::kBasic:
        basic_[k] = j;
        position_[j] = k++;
        break;
      case VariableStatus::kAtLower: x_[j] = lower_[j]; break;
      case VariableStatus::kAtUpper: x_[j] = upper_[j]; break;
      case VariableStatus::kFree: x_[j] = Scalar(0); break;
    }
  }
  has_basis_ = true;
  factor_valid_ = false;
}

template <class Scalar>
Scalar Simplex<Scalar>::ColumnDot(Index j, const Vector& v) const {
  if (j >= n_) return v[j - n_];
  Scalar sum(0);
  for (Index p = col_start_[j]; p < col_start_[j + 1]; ++p) sum += value_[p] * v[row_index_[p]];
  return sum;
}

template <class Scalar>
Scalar Simplex<Scalar>::PhaseReducedCost(Index j, bool phase1) {
  const Scalar c = phase1 ? Scalar(0) : cost_[j];
  if constexpr (kOwnFactor) {
    if (factor_holds_y_ && j < n_) return basis_factor_.ReducedCost(c, j);
  }
  return c - ColumnDot(j, y_);
}

// dense_pricing_ only: d_j = c_j − Σ_i (RA)_ij y_i (0 − … in phase 1) for all columns at once,
// accumulated row by row so the inner loop runs along a contiguous row and vectorizes. Each sum adds the same
// products in the same order (rows ascending) as ColumnDot; the extra terms are (RA)_ij = 0 times
// a finite y_i, i.e. ±0, which leave a sum unchanged, so d_j is bit-identical to
// c_j − ColumnDot(j, y_).
template <class Scalar>
void Simplex<Scalar>::PriceAll(bool phase1) {
  Scalar* d = d_.data();
  for (Index j = 0; j < n_; ++j) d[j] = Scalar(0);
  // Up to four rows per sweep (the terms still added one at a time, rows ascending): fewer loads
  // and stores of d.
  Index count = 0;
  for (Index i = 0; i < m_; ++i)
    if (y_[i] != Scalar(0)) nonzero_rows_[count++] = i;
  const Scalar* a = a_rows_.data();
  Index t = 0;
  for (; t + 4 <= count; t += 4) {
    const Index i0 = nonzero_rows_[t], i1 = nonzero_rows_[t + 1], i2 = nonzero_rows_[t + 2], i3 = nonzero_rows_[t + 3];
    const Scalar y0 = y_[i0], y1 = y_[i1], y2 = y_[i2], y3 = y_[i3];
    const Scalar *r0 = a + i0 * n_, *r1 = a + i1 * n_, *r2 = a + i2 * n_, *r3 = a + i3 * n_;
    for (Index j = 0; j < n_; ++j) d[j] = (((d[j] + r0[j] * y0) + r1[j] * y1) + r2[j] * y2) + r3[j] * y3;
  }
  for (; t + 2 <= count; t += 2) {
    const Index i0 = nonzero_rows_[t], i1 = nonzero_rows_[t + 1];
    const Scalar y0 = y_[i0], y1 = y_[i1];
    const Scalar *r0 = a + i0 * n_, *r1 = a + i1 * n_;
    for (Index j = 0; j < n_; ++j) d[j] = (d[j] + r0[j] * y0) + r1[j] * y1;
  }
  for (; t < count; ++t) {
    const Index i0 = nonzero_rows_[t];
    const Scalar y0 = y_[i0];
    const Scalar* r0 = a + i0 * n_;
    for (Index j = 0; j < n_; ++j) d[j] += r0[j] * y0;
  }
  for (Index j = 0; j < n_; ++j) d[j] = (phase1 ? Scalar(0) : cost_[j]) - d[j];
  for (Index i = 0; i < m_; ++i) d[n_ + i] = (phase1 ? Scalar(0) : cost_[n_ + i]) - y_[i];
}

template <class Scalar>
void Simplex<Scalar>::PlaceNonbasic(Index j) {
  if (HasLower(j)) {
    status_[j] = VariableStatus::kAtLower;
    x_[j] = lower_[j];
  } else if (HasUpper(j)) {
    status_[j] = VariableStatus::kAtUpper;
    x_[j] = upper_[j];
  } else {
    status_[j] = VariableStatus::kFree;
    x_[j] = Scalar(0);
  }
}

template <class Scalar>
void Simplex<Scalar>::CrashBasis() {
  for (Index j = 0; j < n_; ++j) {
    position_[j] = -1;
    PlaceNonbasic(j);
  }
  for (Index i = 0; i < m_; ++i) {
    basic_[i] = n_ + i;
    position_[n_ + i] = i;
    status_[n_ + i] = VariableStatus::kBasic;
  }
  factor_valid_ = false;
}

// Dense LU of the basis with partial pivoting, P B = L U. A column without an acceptable pivot
// is dependent on the previous ones: it leaves the basis and the artificial of a row not yet
// pivoted takes its place; that column is e_k in the permuted, partially eliminated system (LP-011).
template <class Scalar>
void Simplex<Scalar>::Displace(Index j) {
  position_[j] = -1;
  if (HasLower(j) || HasUpper(j)) {
    const bool to_upper =
        HasUpper(j) && (!HasLower(j) || Traits::Abs(x_[j] - upper_[j]) < Traits::Abs(x_[j] - lower_[j]));
    status_[j] = to_upper ? VariableStatus::kAtUpper : VariableStatus::kAtLower;
    x_[j] = to_upper ? upper_[j] : lower_[j];
  } else {
    status_[j] = VariableStatus::kFree;  // keeps its current value
  }
}

template <class Scalar>
bool Simplex<Scalar>::Factorize() {
  if constexpr (kOwnFactor) {
    // The number type's own factorization of B_0 (LPX-013), columns in the sparsity order below;
    // a dependent column at position k is replaced by the artificial of a row without a pivot
    // (LP-011) and the basis factorized again (repairs are rare; each adds an artificial).
    auto count = [&](Index j) { return j < n_ ? col_start_[j + 1] - col_start_[j] : Index(1); };
    for (;;) {
      std::sort(basic_.begin(), basic_.end(), [&](Index a, Index b) {
        const Index ca = count(a), cb = count(b);
        return ca < cb || (ca == cb && a < b);
      });
      for (Index k = 0; k < m_; ++k) {
        const Index j = basic_[k];
        position_[j] = k;
        if (j < n_) {
          lu_.col(k) = a_.col(j);
        } else {
          lu_.col(k).setZero();
          lu_(j - n_, k) = Scalar(1);
        }
      }
      const Index k = basis_factor_.Factorize(lu_);
      if (k < 0) break;
      const auto& rows = basis_factor_.row_order();
      Index p = -1;
      for (Index i = basis_factor_.pivots(); i < m_ && p < 0; ++i)
        if (position_[n_ + rows[i]] < 0) p = i;
      if (p < 0) return false;  // cannot happen: counted in LP-011
      const Index artificial = n_ + rows[p];
      Displace(basic_[k]);
      basic_[k] = artificial;
      position_[artificial] = k;
      status_[artificial] = VariableStatus::kBasic;
      ++repairs_;
    }
    eta_count_ = 0;
    factor_valid_ = true;
    ++refactorizations_;
    return true;
  }
  if constexpr (Traits::kExact) {
    // Exact pivots need only be nonzero, so order for sparsity instead of size: sparse basis
    // columns first (artificials and slacks, then the block-local columns, the coupling columns
    // last) and, per column, the Markowitz row below. On block-angular bases (the robust LP: one
    // block per vertex of G, coupled by c') fill stays inside the blocks and the rationals stay
    // short. Basis positions are labels only; the eta file restarts here.
    auto count = [&](Index j) { return j < n_ ? col_start_[j + 1] - col_start_[j] : Index(1); };
    std::sort(basic_.begin(), basic_.end(), [&](Index a, Index b) {
      const Index ca = count(a), cb = count(b);
      return ca < cb || (ca == cb && a < b);
    });
    for (Index k = 0; k < m_; ++k) position_[basic_[k]] = k;
  }
  for (Index k = 0; k < m_; ++k) {
    const Index j = basic_[k];
    if (j < n_) {
      lu_.col(k) = a_.col(j);
    } else {
      lu_.col(k).setZero();
      lu_(j - n_, k) = Scalar(1);
    }
    Scalar scale(1);
    for (Index i = 0; i < m_; ++i) scale = std::max(scale, Traits::Abs(lu_(i, k)));
    col_scale_[k] = scale;
    perm_[k] = k;
  }
  for (Index k = 0; k < m_; ++k) {
    Index p = k;
    Scalar best = Traits::Abs(lu_(k, k));
    if constexpr (Traits::kExact) {
      // Markowitz: the nonzero of column k whose row has the fewest nonzeros left (least fill).
      Index fewest = m_ + 1;
      best = Scalar(0);
      for (Index i = k; i < m_; ++i) {
        if (lu_(i, k) == Scalar(0)) continue;
        Index row_count = 0;
        for (Index c = k + 1; c < m_ && row_count < fewest; ++c) row_count += lu_(i, c) == Scalar(0) ? 0 : 1;
        if (row_count < fewest) {
          fewest = row_count;
          p = i;
        }
      }
      if (fewest <= m_) best = Traits::Abs(lu_(p, k));
    } else {
      for (Index i = k + 1; i < m_; ++i) {
        const Scalar v = Traits::Abs(lu_(i, k));
        if (v > best) {
          best = v;
          p = i;
        }
      }
    }
    if (!(best > options_.singular_tolerance * col_scale_[k])) {
      // Repair: at least one row at positions ≥ k has its artificial outside the basis.
      p = -1;
      for (Index i = k; i < m_ && p < 0; ++i)
        if (position_[n_ + perm_[i]] < 0) p = i;
      if (p < 0) return false;  // cannot happen: counted in LP-011
      const Index artificial = n_ + perm_[p];
      Displace(basic_[k]);
      basic_[k] = artificial;
      position_[artificial] = k;
      status_[artificial] = VariableStatus::kBasic;
      if (p != k) {
        lu_.row(k).swap(lu_.row(p));
        std::swap(perm_[k], perm_[p]);
      }
      lu_.col(k).setZero();
      lu_(k, k) = Scalar(1);
      ++repairs_;
      continue;
    }
    if (p != k) {
      lu_.row(k).swap(lu_.row(p));
      std::swap(perm_[k], perm_[p]);
    }
    const Scalar pivot = lu_(k, k);
    for (Index i = k + 1; i < m_; ++i) {
      if constexpr (Traits::kExact) {
        if (lu_(i, k) == Scalar(0)) continue;
      }
      lu_(i, k) /= pivot;
    }
    for (Index c = k + 1; c < m_; ++c) {
      const Scalar ukc = lu_(k, c);
      if (ukc == Scalar(0)) continue;
      for (Index i = k + 1; i < m_; ++i) {
        if constexpr (Traits::kExact) {
          if (lu_(i, k) == Scalar(0)) continue;  // a rational product costs more than this test
        }
        lu_(i, c) -= lu_(i, k) * ukc;
      }
    }
  }
  eta_count_ = 0;
  factor_valid_ = true;
  ++refactorizations_;
  return true;
}

// v ← B⁻¹ v: B_0⁻¹ = U⁻¹ L⁻¹ P, then the etas in the order they were added.
template <class Scalar>
void Simplex<Scalar>::Ftran(Vector& v) {
  if constexpr (kOwnFactor) {
    basis_factor_.Solve(v);
    ApplyEtas(v);
    return;
  }
  Vector& w = work_;
  for (Index k = 0; k < m_; ++k) w[k] = v[perm_[k]];
  if constexpr (Traits::kExact) {
    // The same solves entry by entry, skipping the zeros of the sparse factors.
    for (Index k = 0; k < m_; ++k) {
      if (w[k] == Scalar(0)) continue;
      for (Index i = k + 1; i < m_; ++i)
        if (lu_(i, k) != Scalar(0)) w[i] -= w[k] * lu_(i, k);
    }
    for (Index k = m_ - 1; k >= 0; --k) {
      if (w[k] == Scalar(0)) continue;
      w[k] /= lu_(k, k);
      for (Index i = 0; i < k; ++i)
        if (lu_(i, k) != Scalar(0)) w[i] -= w[k] * lu_(i, k);
    }
    v = w;
    ApplyEtas(v);
    return;
  }
  for (Index k = 0; k < m_; ++k) {
    const Scalar wk = w[k];
    if (wk == Scalar(0)) continue;
    w.tail(m_ - k - 1) -= wk * lu_.col(k).tail(m_ - k - 1);
  }
  for (Index k = m_ - 1; k >= 0; --k) {
    w[k] /= lu_(k, k);
    const Scalar wk = w[k];
    if (wk == Scalar(0)) continue;
    w.head(k) -= wk * lu_.col(k).head(k);
  }
  v = w;
  ApplyEtas(v);
}

// v ← E_k ⋯ E_1 v, the etas in the order they were added: E v has t = v_r/α_r at r and
// v_i − α_i t elsewhere. An exact type skips the zeros of α entry by entry.
template <class Scalar>
void Simplex<Scalar>::ApplyEtas(Vector& v) const {
  for (int e = 0; e < eta_count_; ++e) {
    const Index r = eta_row_[e];
    const Scalar t = v[r] / eta_alpha_(r, e);
    if (t != Scalar(0)) {
      if constexpr (Traits::kExact) {
        for (Index i = 0; i < m_; ++i)
          if (eta_alpha_(i, e) != Scalar(0)) v[i] -= t * eta_alpha_(i, e);
      } else {
        v -= t * eta_alpha_.col(e);
      }
    }
    v[r] = t;
  }
}

// v ← B⁻ᵀ v: the transposed etas in reverse order, then Uᵀ, Lᵀ and Pᵀ.
template <class Scalar>
void Simplex<Scalar>::Btran(Vector& v) {
  if constexpr (Traits::kExact) {
    // The same solves entry by entry, skipping the zeros of the sparse factors.
    for (int e = eta_count_ - 1; e >= 0; --e) {
      const Index r = eta_row_[e];
      Scalar sum = v[r];
      for (Index i = 0; i < m_; ++i)
        if (i != r && eta_alpha_(i, e) != Scalar(0) && v[i] != Scalar(0)) sum -= eta_alpha_(i, e) * v[i];
      v[r] = sum / eta_alpha_(r, e);
    }
    if constexpr (kOwnFactor) {
      basis_factor_.SolveTransposed(v);
      return;
    }
    Vector& w = work_;
    for (Index k = 0; k < m_; ++k) {
      Scalar sum = v[k];
      for (Index i = 0; i < k; ++i)
        if (lu_(i, k) != Scalar(0) && w[i] != Scalar(0)) sum -= lu_(i, k) * w[i];
      w[k] = sum / lu_(k, k);
    }
    for (Index k = m_ - 1; k >= 0; --k)
      for (Index i = k + 1; i < m_; ++i)
        if (lu_(i, k) != Scalar(0) && w[i] != Scalar(0)) w[k] -= lu_(i, k) * w[i];
    for (Index k = 0; k < m_; ++k) v[perm_[k]] = w[k];
    return;
  }
  for (int e = eta_count_ - 1; e >= 0; --e) {
    // (Eᵀv)_r = (v_r − Σ_{i≠r} α_i v_i)/α_r, the sum taken as αᵀv − α_r v_r.
    const Index r = eta_row_[e];
    const Scalar ar = eta_alpha_(r, e);
    const Scalar dot = eta_alpha_.col(e).dot(v);
    v[r] = (v[r] - (dot - ar * v[r])) / ar;
  }
  Vector& w = work_;
  for (Index k = 0; k < m_; ++k) w[k] = (v[k] - lu_.col(k).head(k).dot(w.head(k))) / lu_(k, k);
  for (Index k = m_ - 1; k >= 0; --k) w[k] -= lu_.col(k).tail(m_ - k - 1).dot(w.tail(m_ - k - 1));
  for (Index k = 0; k < m_; ++k) v[perm_[k]] = w[k];
}

template <class Scalar>
void Simplex<Scalar>::ComputeBasicValues() {
  for (Index i = 0; i < m_; ++i) rhs_[i] = b_[i];
  for (Index j = 0; j < n_; ++j) {
    if (status_[j] == VariableStatus::kBasic) continue;
    const Scalar xj = x_[j];
    if (xj == Scalar(0)) continue;
    for (Index p = col_start_[j]; p < col_start_[j + 1]; ++p) rhs_[row_index_[p]] -= value_[p] * xj;
  }
  Ftran(rhs_);
  for (Index k = 0; k < m_; ++k) x_[basic_[k]] = rhs_[k];
}

// ‖A x + a − b‖∞ relative to 1 + max_i (|b_i| + Σ_j |A_ij x_j|) (LP-003): the basis equations
// B x_B = b − N x_N checked against the data.
template <class Scalar>
Scalar Simplex<Scalar>::BasicResidual() {
  for (Index i = 0; i < m_; ++i) {
    rhs_[i] = -b_[i];
    work_[i] = Traits::Abs(b_[i]);
  }
  for (Index j = 0; j < n_; ++j) {
    const Scalar xj = x_[j];
    if (xj == Scalar(0)) continue;
    for (Index p = col_start_[j]; p < col_start_[j + 1]; ++p) {
      const Scalar t = value_[p] * xj;
      rhs_[row_index_[p]] += t;
      work_[row_index_[p]] += Traits::Abs(t);
    }
  }
  for (Index i = 0; i < m_; ++i) {
    rhs_[i] += x_[n_ + i];
    work_[i] += Traits::Abs(x_[n_ + i]);
  }
  Scalar res(0), scale(0);
  for (Index i = 0; i < m_; ++i) {
    res = std::max(res, Traits::Abs(rhs_[i]));
    scale = std::max(scale, work_[i]);
  }
  const Scalar rel = res / (Scalar(1) + scale);
  max_residual_ = std::max(max_residual_, Traits::ToDouble(rel));
  return rel;
}

// ‖c_B − Bᵀy‖∞ relative to 1 + max_k (|c_Bk| + Σ_i |B_ik y_i|), with c_B the current phase costs
// (basic_cost_): how well y solves its BTRAN, checked against the data (LP-003).
template <class Scalar>
Scalar Simplex<Scalar>::DualResidual() const {
  Scalar res(0), scale(0);
  for (Index k = 0; k < m_; ++k) {
    const Index j = basic_[k];
    Scalar dot(0), magnitude(0);
    if (j >= n_) {
      dot = y_[j - n_];
      magnitude = Traits::Abs(dot);
    } else {
      for (Index p = col_start_[j]; p < col_start_[j + 1]; ++p) {
        const Scalar t = value_[p] * y_[row_index_[p]];
        dot += t;
        magnitude += Traits::Abs(t);
      }
    }
    res = std::max(res, Traits::Abs(basic_cost_[k] - dot));
    scale = std::max(scale, Traits::Abs(basic_cost_[k]) + magnitude);
  }
  return res / (Scalar(1) + scale);
}

// l_j − δ(1 + |l_j|) and u_j + δ(1 + |u_j|); the bounds themselves when an exact type has δ = 0
// (no rational arithmetic).
template <class Scalar>
Scalar Simplex<Scalar>::RelaxedLower(Index j, const Scalar& delta) const {
  if constexpr (Traits::kExact) {
    if (delta == Scalar(0)) return lower_[j];
  }
  return lower_[j] - delta * (Scalar(1) + Traits::Abs(lower_[j]));
}

template <class Scalar>
Scalar Simplex<Scalar>::RelaxedUpper(Index j, const Scalar& delta) const {
  if constexpr (Traits::kExact) {
    if (delta == Scalar(0)) return upper_[j];
  }
  return upper_[j] + delta * (Scalar(1) + Traits::Abs(upper_[j]));
}

// Phase costs of the basic variables: −1 below its lower bound, +1 above its upper bound, 0
// otherwise (composite phase 1); the true costs when every basic variable is feasible.
template <class Scalar>
Scalar Simplex<Scalar>::PhaseCosts(bool* phase1) {
  const Scalar delta = options_.primal_feasibility_tolerance;
  Scalar infeasibility(0);
  *phase1 = false;
  for (Index k = 0; k < m_; ++k) {
    const Index j = basic_[k];
    const Scalar xj = x_[j];
    basic_cost_[k] = Scalar(0);
    if (HasLower(j) && xj < RelaxedLower(j, delta)) {
      basic_cost_[k] = Scalar(-1);
      infeasibility += lower_[j] - xj;
      *phase1 = true;
    } else if (HasUpper(j) && xj > RelaxedUpper(j, delta)) {
      basic_cost_[k] = Scalar(1);
      infeasibility += xj - upper_[j];
      *phase1 = true;
    }
  }
  if (!*phase1)
    for (Index k = 0; k < m_; ++k) basic_cost_[k] = cost_[basic_[k]];
  return infeasibility;
}

// Exact types: Dantzig pricing on double images of A, c and y (cheap; y may be a huge rational),
// estimates within 1e−11 of their terms' magnitude ignored; the candidate is then decided by its
// exact d_q. Returns −1 (and the caller prices exactly) when no estimate qualifies or the
// candidate is not exactly eligible, so every verdict is still priced exactly.
template <class Scalar>
typename Simplex<Scalar>::Index Simplex<Scalar>::EstimatedEntering(bool phase1, const Scalar& tau, Scalar* dq) {
  for (Index i = 0; i < m_; ++i) approx_y_[i] = Traits::ToDouble(y_[i]);
  Index q = -1;
  double best = 0.0;
  for (Index j = 0; j < total_; ++j) {
    const VariableStatus st = status_[j];
    if (st == VariableStatus::kBasic || IsFixed(j)) continue;
    double dj = phase1 ? 0.0 : approx_cost_[j];
    double magnitude = std::abs(dj);
    if (j >= n_) {
      dj -= approx_y_[j - n_];
      magnitude += std::abs(approx_y_[j - n_]);
    } else {
      for (Index p = col_start_[j]; p < col_start_[j + 1]; ++p) {
        const double t = approx_value_[p] * approx_y_[row_index_[p]];
        dj -= t;
        magnitude += std::abs(t);
      }
    }
    if (!(std::abs(dj) > 1e-11 * magnitude) || std::abs(dj) <= best) continue;
    if ((st == VariableStatus::kAtLower && dj < 0.0) || (st == VariableStatus::kAtUpper && dj > 0.0) ||
        st == VariableStatus::kFree) {
      best = std::abs(dj);
      q = j;
    }
  }
  if (q < 0) return -1;
  const Scalar d = PhaseReducedCost(q, phase1);
  const VariableStatus st = status_[q];
  const bool eligible = (st == VariableStatus::kAtLower && d < -tau) || (st == VariableStatus::kAtUpper && d > tau) ||
                        (st == VariableStatus::kFree && Traits::Abs(d) > tau);
  if (!eligible) return -1;
  *dq = d;
  return q;
}

template <class Scalar>
void Simplex<Scalar>::ExportBasis(LpBasis* basis) const {
  basis->structural.assign(status_.begin(), status_.begin() + n_);
  basis->artificial.assign(status_.begin() + n_, status_.end());
}

template <class Scalar>
LpStatus Simplex<Scalar>::Solve(Summary* summary) {
  if (summary == nullptr) throw std::invalid_argument("summary: must not be null");
  const auto start = std::chrono::steady_clock::now();
  Summary& s = *summary;
  if (s.message.capacity() < 160) s.message.reserve(160);
  s.iterations = s.pivots = s.bound_flips = s.phase1_iterations = 0;
  s.degenerate_pivots = s.bland_pivots = s.refactorizations = s.basis_repairs = 0;
  s.warm_start = false;
  s.max_residual = 0.0;
  std::string why;
  if (!options_.Validate(&why)) {
    s.status = LpStatus::kInvalidOptions;
    s.message = why;
    return s.status;
  }
  if (!has_problem_) throw std::invalid_argument("problem: Simplex::Load was not called");
  const int interval = options_.refactor_interval;
  if (eta_alpha_.cols() < interval) {
    eta_alpha_.resize(m_, interval);
    eta_row_.assign(interval, 0);
    factor_valid_ = false;
  }
  refactorizations_ = repairs_ = 0;
  factor_holds_y_ = false;
  for (Index j = 0; j < total_; ++j) devex_weight_[j] = Scalar(1);
  const bool devex = options_.pricing == Pricing::kDevex;
  max_residual_ = 0.0;
  s.warm_start = has_basis_;
  if (!has_basis_) {
    CrashBasis();
    has_basis_ = true;
  }
  const bool fresh = !factor_valid_ || eta_count_ >= interval;
  if (fresh) Factorize();
  ComputeBasicValues();

  const Scalar delta = options_.primal_feasibility_tolerance;
  const Scalar tau_phase2 = options_.optimality_tolerance * std::max(Scalar(1), c_norm_);
  const Scalar tau_phase1 = options_.phase1_tolerance;
  int consecutive_degenerate = 0;
  int since_check = 0;
  // The current values come from a fresh factorization (LP-003): true after Factorize() and
  // ComputeBasicValues() with no eta since, so a verdict reached before the first pivot needs no
  // second factorization to confirm it. Exact arithmetic has no drift: its values are always as
  // good as fresh, so an exact type never refactorizes to confirm a verdict.
  constexpr bool kAlwaysVerified = Traits::kExact;
  bool verified = kAlwaysVerified || fresh;
  LpStatus status = LpStatus::kNotRun;
  const char* message = "";
  Index ray_entering = -1;
  Scalar ray_sign(0);
  bool priced_phase2 = false;  // d_ = c − Aᵀy_ for the current y_ (its last pricing was in phase 2)

  auto refresh = [&] {
    Factorize();
    ComputeBasicValues();
    since_check = 0;
    verified = true;
  };

  for (;;) {
    if (s.iterations >= options_.max_iterations) {
      if constexpr (kOwnFactor) {
        if (eta_count_ >= interval) {  // the basic values of the last pivot (see the pivot update)
          Factorize();
          ComputeBasicValues();
        }
      }
      status = LpStatus::kIterationLimit;
      message = "max_iterations reached";
      break;
    }
    if (eta_count_ >= interval) {
      Factorize();
      ComputeBasicValues();
      verified = true;
    }
    // Exact values have no drift: the residual is 0 by construction, so exact types skip the check.
    if (!Traits::kExact && since_check >= options_.residual_check_interval) {
      since_check = 0;
      if (BasicResidual() > options_.residual_tolerance) {
        refresh();
        if (BasicResidual() > options_.residual_tolerance) {
          status = LpStatus::kNumericalFailure;
          message = "basis residual above residual_tolerance after refactorization";
          break;
        }
      }
    }
    bool phase1 = false;
    PhaseCosts(&phase1);
    y_ = basic_cost_;
    Btran(y_);
    factor_holds_y_ = kOwnFactor;

    // Pricing: Dantzig (largest |d_j|) or Bland (smallest eligible index).
    const bool bland = options_.pricing == Pricing::kBland ||
                       (options_.anti_cycling && consecutive_degenerate >= options_.degenerate_pivots_before_bland);
    const Scalar tau = phase1 ? tau_phase1 : tau_phase2;
    Index q = -1;
    Scalar dq(0), best(0);
    // An exact type first prices on double estimates (EstimatedEntering); the exact pass below
    // runs when that finds no candidate, and always under Bland's rule or Devex.
    bool estimated = false;
    if constexpr (Traits::kExact) {
      if (!bland && !devex) {
        q = EstimatedEntering(phase1, tau, &dq);
        estimated = q >= 0;
      }
    }
    // The exact pass of an exact type skips the columns whose double estimate of d_j proves them
    // not eligible (LPX-001): with ã, ỹ, c̃ the double images (relative error ≤ 2⁻⁵² each, in the
    // normal range) and M = |c̃_j| + Σ|ã_ij ỹ_i|, the computed estimate is within (k + 4)·2⁻⁵²·M
    // of the exact d_j (k the column's nonzeros), below the bound used, so a larger estimate has
    // d_j's sign. Only columns with an inconclusive estimate are priced exactly.
    bool filter = false;
    if constexpr (Traits::kExact) {
      if (!estimated) {
        filter = true;
        for (Index i = 0; i < m_; ++i) {
          if (bland || devex) approx_y_[i] = Traits::ToDouble(y_[i]);
          const double a = std::abs(approx_y_[i]);
          if (y_[i] != Scalar(0) && !(a > 1e-200 && a < 1e200)) filter = false;
        }
      }
    }
    [[maybe_unused]] auto ruled_out = [&](Index j, VariableStatus st) {
      double dj = phase1 ? 0.0 : approx_cost_[j];
      if (!phase1 && dj == 0.0 && cost_[j] != Scalar(0)) return false;
      double magnitude = std::abs(dj);
      Index terms = 1;
      if (j >= n_) {
        dj -= approx_y_[j - n_];
        magnitude += std::abs(approx_y_[j - n_]);
      } else {
        for (Index p = col_start_[j]; p < col_start_[j + 1]; ++p) {
          const double a = approx_value_[p];
          if (!(std::abs(a) > 1e-200)) return false;
          const double t = a * approx_y_[row_index_[p]];
          dj -= t;
          magnitude += std::abs(t);
        }
        terms = col_start_[j + 1] - col_start_[j];
      }
      if (!(std::abs(dj) > static_cast<double>(terms + 4) * 4.5e-16 * magnitude + 1e-290)) return false;
      return (st == VariableStatus::kAtLower && dj > 0.0) || (st == VariableStatus::kAtUpper && dj < 0.0);
    };
    // With dense_pricing_ PriceAll has every d_j; otherwise each candidate's d_j is computed in the
    // loop (the loop is instantiated for both cases, so neither pays for the other's test).
    [[maybe_unused]] double y_max = 0.0;  // ‖y‖∞ for the rounding floor of d_j
    if constexpr (!Traits::kExact)
      for (Index i = 0; i < m_; ++i) y_max = std::max(y_max, Traits::ToDouble(Traits::Abs(y_[i])));
    priced_phase2 = dense_pricing_ && !phase1;
    if (dense_pricing_) PriceAll(phase1);
    auto choose = [&](auto dense) {
      for (Index j = 0; !estimated && j < total_; ++j) {
        const VariableStatus st = status_[j];
        if (st == VariableStatus::kBasic || IsFixed(j)) continue;
        if constexpr (Traits::kExact) {
          if (filter && ruled_out(j, st)) continue;
        }
        if constexpr (kOwnFactor) {
          // τ = 0: the sign of d_j decides eligibility; only an eligible d_j is formed exactly.
          if (factor_holds_y_ && j < n_ && tau == Scalar(0)) {
            const int sign = basis_factor_.ReducedCostSign(phase1 ? Scalar(0) : cost_[j], j);
            if (!((st == VariableStatus::kAtLower && sign < 0) || (st == VariableStatus::kAtUpper && sign > 0) ||
                  (st == VariableStatus::kFree && sign != 0)))
              continue;
          }
        }
        if constexpr (!decltype(dense)::value) d_[j] = PhaseReducedCost(j, phase1);
        const Scalar dj = d_[j];
        const bool eligible = (st == VariableStatus::kAtLower && dj < -tau) ||
                              (st == VariableStatus::kAtUpper && dj > tau) ||
                              (st == VariableStatus::kFree && Traits::Abs(dj) > tau);
        if (!eligible) continue;
        if constexpr (!Traits::kExact) {
          const double floor = rounding_y_[j] * y_max + (phase1 ? 0.0 : rounding_cost_[j] * Traits::ToDouble(Traits::Abs(cost_[j])));
          if (!(std::abs(dj) > floor)) continue;
        }
        if (bland) {
          q = j;
          dq = dj;
          break;
        }
        const Scalar score = devex ? dj * dj / devex_weight_[j] : Traits::Abs(dj);
        if (score > best) {
          best = score;
          q = j;
          dq = dj;
        }
      }
    };
    if (dense_pricing_) {
      choose(std::true_type{});
    } else {
      choose(std::false_type{});
    }
    if (q < 0) {
      // LP-003 (d): a verdict rests on values from a fresh factorization whose residual is within
      // residual_tolerance, or on values at most residual_check_interval etas old whose primal and
      // dual residuals, both checked against the data, are within residual_tolerance/1000 (a
      // refactorization would then change only rounding, and it costs more than the few pivots
      // of a warm solve).
      if (!verified) {
        const Scalar tiny = options_.residual_tolerance / Scalar(1000);
        if (!(eta_count_ <= options_.residual_check_interval && BasicResidual() <= tiny && DualResidual() <= tiny)) {
          refresh();
          continue;
        }
      } else if (!Traits::kExact && BasicResidual() > options_.residual_tolerance) {
        status = LpStatus::kNumericalFailure;
        message = "basis residual above residual_tolerance at termination";
        break;
      }
      status = phase1 ? LpStatus::kInfeasible : LpStatus::kOptimal;
      message = phase1 ? "infeasible: phase 1 optimal with positive infeasibility" : "optimal";
      break;
    }

    // FTRAN: α = B⁻¹ A_q; x_q moves by σθ, the basic variables by −σθα.
    for (Index i = 0; i < m_; ++i) alpha_[i] = Scalar(0);
    if (q < n_) {
      for (Index p = col_start_[q]; p < col_start_[q + 1]; ++p) alpha_[row_index_[p]] = value_[p];
    } else {
      alpha_[q - n_] = Scalar(1);
    }
    Ftran(alpha_);
    const Scalar sigma = dq < Scalar(0) ? Scalar(1) : Scalar(-1);
    Scalar alpha_max(0);
    for (Index i = 0; i < m_; ++i) alpha_max = std::max(alpha_max, Traits::Abs(alpha_[i]));
    const Scalar pivot_floor = options_.pivot_tolerance * std::max(Scalar(1), alpha_max);

    // Ratio test. For basic i with a = σα_i ≠ 0 the blocking bound is the one x_i moves toward; in
    // phase 1 an infeasible variable blocks where it becomes feasible and never on its far side.
    auto blocking = [&](Index i, Scalar* ratio, Scalar* relaxed, bool* to_upper) -> bool {
      const Scalar a = sigma * alpha_[i];
      if (Traits::Abs(alpha_[i]) <= pivot_floor) return false;
      const Index j = basic_[i];
      const Scalar xj = x_[j];
      const bool below = HasLower(j) && xj < RelaxedLower(j, delta);
      const bool above = HasUpper(j) && xj > RelaxedUpper(j, delta);
      Scalar bound;
      if (a > Scalar(0)) {  // x_j decreases
        if (above) {
          bound = upper_[j];
          *to_upper = true;
        } else if (below || !HasLower(j)) {
          return false;
        } else {
          bound = lower_[j];
          *to_upper = false;
        }
        *ratio = (xj - bound) / a;
        if constexpr (Traits::kExact) {
          if (delta == Scalar(0)) {  // no relaxation: spare the exact division
            *relaxed = *ratio;
            return true;
          }
        }
        *relaxed = (xj - bound + delta * (Scalar(1) + Traits::Abs(bound))) / a;
      } else {  // x_j increases
        if (below) {
          bound = lower_[j];
          *to_upper = false;
        } else if (above || !HasUpper(j)) {
          return false;
        } else {
          bound = upper_[j];
          *to_upper = true;
        }
        *ratio = (bound - xj) / -a;
        if constexpr (Traits::kExact) {
          if (delta == Scalar(0)) {
            *relaxed = *ratio;
            return true;
          }
        }
        *relaxed = (bound - xj + delta * (Scalar(1) + Traits::Abs(bound))) / -a;
      }
      return true;
    };
    Index r = -1;
    bool leave_to_upper = false;
    Scalar theta(0);
    Scalar ratio, relaxed;
    bool to_upper = false;
    // Exact arithmetic with δ = 0: Harris' bound θ_max is the minimum ratio itself, so one pass
    // picks the same row (the first of largest |α_i| among the minimum ratios) with half the
    // exact divisions.
    bool one_pass = false;
    if constexpr (Traits::kExact) one_pass = options_.harris_ratio_test && !bland && delta == Scalar(0);
    if (one_pass) {
      Scalar best_alpha(0);
      for (Index i = 0; i < m_; ++i) {
        if (!blocking(i, &ratio, &relaxed, &to_upper)) continue;
        const bool smaller = r < 0 || ratio < theta;
        if (smaller || (ratio == theta && Traits::Abs(alpha_[i]) > best_alpha)) {
          best_alpha = Traits::Abs(alpha_[i]);
          r = i;
          theta = ratio;
          leave_to_upper = to_upper;
        }
      }
    } else if (options_.harris_ratio_test && !bland) {
      bool any = false;
      Scalar theta_max(0);
      for (Index i = 0; i < m_; ++i) {
        if (!blocking(i, &ratio, &relaxed, &to_upper)) continue;
        if (!any || relaxed < theta_max) theta_max = relaxed;
        any = true;
      }
      if (any) {
        Scalar best_alpha(0);
        for (Index i = 0; i < m_; ++i) {
          if (!blocking(i, &ratio, &relaxed, &to_upper)) continue;
          if (ratio <= theta_max && Traits::Abs(alpha_[i]) > best_alpha) {
            best_alpha = Traits::Abs(alpha_[i]);
            r = i;
            theta = ratio;
            leave_to_upper = to_upper;
          }
        }
      }
    } else {
      // Textbook minimum ratio; ties go to the smallest variable index (Bland).
      for (Index i = 0; i < m_; ++i) {
        if (!blocking(i, &ratio, &relaxed, &to_upper)) continue;
        if (r < 0 || ratio < theta || (ratio == theta && basic_[i] < basic_[r])) {
          r = i;
          theta = ratio;
          leave_to_upper = to_upper;
        }
      }
    }
    if (theta < Scalar(0)) theta = Scalar(0);
    bool flip = false;
    if (HasLower(q) && HasUpper(q) && status_[q] != VariableStatus::kFree) {
      const Scalar span = upper_[q] - lower_[q];
      if (r < 0 || span <= theta) {
        flip = true;
        theta = span;
      }
    }
    if (r < 0 && !flip) {
      if (phase1) {
        if (!verified) {
          refresh();
          continue;
        }
        status = LpStatus::kNumericalFailure;
        message = "phase 1 found no blocking variable";
        break;
      }
      status = LpStatus::kUnbounded;
      message = "unbounded: improving ray with no blocking bound";
      ray_entering = q;
      ray_sign = sigma;
      break;
    }
    if (!flip && (devex || !Traits::kExact)) {
      // Accuracy: the pivot from the updated column must match the pivot row e_rᵀB⁻¹ times A_q
      // (an exact type has nothing to check; it computes the row only for the Devex weights).
      for (Index i = 0; i < m_; ++i) rho_[i] = Scalar(0);
      rho_[r] = Scalar(1);
      factor_holds_y_ = false;
      Btran(rho_);
      const Scalar check = ColumnDot(q, rho_);
      if (Traits::Abs(check - alpha_[r]) > options_.pivot_agreement_tolerance * (Scalar(1) + Traits::Abs(alpha_[r])) &&
          !verified) {
        refresh();
        continue;
      }
      if (devex) {
        // w_j ← max(w_j, (α_rj/α_r)² w_q) along the pivot row α_rj = ρᵀA_j; w_leaving = max(w_q/α_r², 1).
        const Scalar wq = devex_weight_[q];
        const Scalar ar = alpha_[r];
        for (Index j = 0; j < total_; ++j) {
          if (status_[j] == VariableStatus::kBasic || IsFixed(j) || j == q) continue;
          const Scalar alpha_rj = ColumnDot(j, rho_) / ar;
          if (alpha_rj == Scalar(0)) continue;
          devex_weight_[j] = std::max(devex_weight_[j], alpha_rj * alpha_rj * wq);
        }
        devex_weight_[basic_[r]] = std::max(wq / (ar * ar), Scalar(1));
      }
    }

    const Scalar step = sigma * theta;
    // kOwnFactor with a refactorization due after this pivot: the next iteration recomputes the
    // basic values from the fresh factors (also before an iteration-limit exit), so they are not
    // updated here.
    const bool basics_recomputed = kOwnFactor && !flip && eta_count_ + 1 >= interval;
    if (step != Scalar(0)) {
      x_[q] += step;
      if (!basics_recomputed)
        for (Index i = 0; i < m_; ++i)
          if (alpha_[i] != Scalar(0)) x_[basic_[i]] -= step * alpha_[i];
    }
    if (flip) {
      const bool was_lower = status_[q] == VariableStatus::kAtLower;
      status_[q] = was_lower ? VariableStatus::kAtUpper : VariableStatus::kAtLower;
      x_[q] = was_lower ? upper_[q] : lower_[q];
      ++s.bound_flips;
    } else {
      const Index leaving = basic_[r];
      x_[leaving] = leave_to_upper ? upper_[leaving] : lower_[leaving];
      status_[leaving] = (leave_to_upper && !IsFixed(leaving)) ? VariableStatus::kAtUpper : VariableStatus::kAtLower;
      position_[leaving] = -1;
      basic_[r] = q;
      position_[q] = r;
      status_[q] = VariableStatus::kBasic;
      for (Index i = 0; i < m_; ++i) eta_alpha_(i, eta_count_) = alpha_[i];
      eta_row_[eta_count_] = r;
      ++eta_count_;
      ++s.pivots;
    }
    if (theta <= options_.degenerate_step_tolerance * (Scalar(1) + Traits::Abs(x_[q]))) {
      ++s.degenerate_pivots;
      ++consecutive_degenerate;
    } else {
      consecutive_degenerate = 0;
    }
    if (bland) ++s.bland_pivots;
    if (phase1) ++s.phase1_iterations;
    ++s.iterations;
    ++since_check;
    verified = kAlwaysVerified;
  }

  // Overflow or 0·∞ somewhere (e.g. data spanning more than the double range) must not pass as a
  // verdict: every reported number is finite.
  // (Exact rationals are always finite.)
  if (!Traits::kExact &&
      (status == LpStatus::kOptimal || status == LpStatus::kInfeasible || status == LpStatus::kUnbounded)) {
    bool finite = true;
    for (Index j = 0; j < total_ && finite; ++j) finite = Traits::IsFinite(x_[j]);
    for (Index i = 0; i < m_ && finite; ++i)
      finite = Traits::IsFinite(y_[i]) && (status != LpStatus::kUnbounded || Traits::IsFinite(alpha_[i]));
    if (!finite) {
      status = LpStatus::kNumericalFailure;
      message = "non-finite value in the solution (data beyond double range?)";
    }
  }
  // Results (outside the pivot loop; sized once, so a reused Summary allocates nothing).
  s.status = status;
  s.message = message;
  s.x.resize(n_);
  for (Index j = 0; j < n_; ++j) s.x[j] = x_[j];
  s.objective = Scalar(0);
  for (Index j = 0; j < n_; ++j) s.objective += problem_.c[j] * x_[j];
  s.y.resize(m_);
  for (Index i = 0; i < m_; ++i) s.y[i] = row_scale_[i] * y_[i];  // duals of the unscaled rows
  s.reduced_costs.resize(options_.report_reduced_costs ? n_ : 0);
  if (!options_.report_reduced_costs) {
    // LP-017: nobody reads them.
  } else if (dense_pricing_) {
    if (!priced_phase2) PriceAll(false);  // cost_ holds c for the structural columns
    for (Index j = 0; j < n_; ++j) s.reduced_costs[j] = d_[j];
  } else {
    for (Index j = 0; j < n_; ++j) s.reduced_costs[j] = PhaseReducedCost(j, false);  // cost_ = c here
  }
  s.farkas.resize(m_);
  s.farkas.setZero();
  s.ray.resize(n_);
  s.ray.setZero();
  if (status == LpStatus::kInfeasible) {
    Scalar norm(0);
    for (Index i = 0; i < m_; ++i) norm = std::max(norm, Traits::Abs(s.y[i]));
    if (norm > Scalar(0))
      for (Index i = 0; i < m_; ++i) s.farkas[i] = s.y[i] / norm;
    // A verdict carries its proof (LP-008): a certificate whose gap is within rounding of its terms
    // proves nothing, the data is then a rounding error away from a feasible problem.
    // An exact type checks the exact gap yᵀb − h(Aᵀy) > 0 instead, with no zero tolerance.
    bool proven = false;
    if constexpr (Traits::kExact) {
      Scalar gap(0);
      proven = FarkasGap(problem_, s.farkas, &gap) && gap > Scalar(0);
    } else {
      proven = CheckFarkasCertificate(problem_, s.farkas).valid(Traits::CertificateTolerance());
    }
    if (!proven) {
      status = s.status = LpStatus::kNumericalFailure;
      s.message = "infeasibility not certified: the Farkas gap is within rounding of its terms (LP-008)";
    }
  } else if (status == LpStatus::kUnbounded) {
    if (ray_entering < n_) s.ray[ray_entering] = ray_sign;
    for (Index i = 0; i < m_; ++i)
      if (basic_[i] < n_) s.ray[basic_[i]] = -ray_sign * alpha_[i];
    Scalar norm(0);
    for (Index j = 0; j < n_; ++j) norm = std::max(norm, Traits::Abs(s.ray[j]));
    if (norm > Scalar(0))
      for (Index j = 0; j < n_; ++j) s.ray[j] /= norm;
    // The same for the ray (LP-009): a slope cᵀd within rounding of its terms proves no descent.
    if constexpr (!Traits::kExact) {
      if (!CheckUnboundedRay(problem_, s.ray).valid(Traits::CertificateTolerance())) {
        status = s.status = LpStatus::kNumericalFailure;
        s.message = "unboundedness not certified: the ray's slope or residual is within rounding (LP-009)";
      }
    }
  }
  ExportBasis(&s.basis);
  s.refactorizations = refactorizations_;
  s.basis_repairs = repairs_;
  s.max_residual = max_residual_;
  s.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return status;
}

template <class Scalar>
std::string Simplex<Scalar>::Summary::BriefReport() const {
  std::ostringstream out;
  out << "simplex: " << ToString(status) << " (" << message << "), objective " << Traits::ToDouble(objective)
      << ", " << iterations << " iterations (" << phase1_iterations << " in phase 1), " << time_ms << " ms";
  return out.str();
}

template <class Scalar>
std::string Simplex<Scalar>::Summary::FullReport() const {
  std::ostringstream out;
  out << BriefReport() << "\n"
      << "  start            " << (warm_start ? "warm" : "cold") << "\n"
      << "  pivots           " << pivots << "\n"
      << "  bound flips      " << bound_flips << "\n"
      << "  degenerate       " << degenerate_pivots << "\n"
      << "  Bland pivots     " << bland_pivots << "\n"
      << "  refactorizations " << refactorizations << "\n"
      << "  basis repairs    " << basis_repairs << "\n"
      << "  max residual     " << max_residual << "\n";
  return out.str();
}

}  // namespace polystance
