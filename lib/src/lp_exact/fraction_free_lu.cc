// Fraction-free Bareiss factorization and solves of an exact basis (LPX-013); see the header.

#include "lp_exact/fraction_free_lu.h"

#include <utility>

namespace polystance {
namespace internal {

namespace {

void InitAll(std::vector<__mpz_struct>* v, std::size_t n) {
  v->resize(n);
  for (auto& z : *v) mpz_init(&z);
}
void ClearAll(std::vector<__mpz_struct>* v) {
  for (auto& z : *v) mpz_clear(&z);
  v->clear();
}

}  // namespace

FractionFreeLu::~FractionFreeLu() {
  Clear();
  ClearAll(&column_value_);
  ClearAll(&column_scale_);
}

FractionFreeLu::FractionFreeLu(const FractionFreeLu& other) { *this = other; }

// A copy holds the same factors, dual image and columns (a Simplex copied with a valid
// factorization solves with it).
FractionFreeLu& FractionFreeLu::operator=(const FractionFreeLu& other) {
  if (this == &other) return *this;
  Clear();
  if (other.init_) {
    Reserve(other.m_);
    auto copy = [](std::vector<__mpz_struct>* to, const std::vector<__mpz_struct>& from) {
      for (std::size_t i = 0; i < from.size(); ++i) mpz_set(&(*to)[i], &from[i]);
    };
    copy(&a_, other.a_);
    copy(&pivot_, other.pivot_);
    copy(&scale_, other.scale_);
    copy(&y_, other.y_);
    perm_ = other.perm_;
    level_ = other.level_;
    mpz_set(y_denominator_, other.y_denominator_);
  }
  CopyColumns(other);
  return *this;
}

FractionFreeLu::FractionFreeLu(FractionFreeLu&& other) noexcept { *this = std::move(other); }

FractionFreeLu& FractionFreeLu::operator=(FractionFreeLu&& other) noexcept {
  if (this == &other) return *this;
  // Ownership of every integer moves with the vectors and the swapped scalars.
  std::swap(m_, other.m_);
  a_.swap(other.a_);
  pivot_.swap(other.pivot_);
  scale_.swap(other.scale_);
  u_.swap(other.u_);
  z_.swap(other.z_);
  y_.swap(other.y_);
  column_value_.swap(other.column_value_);
  column_scale_.swap(other.column_scale_);
  column_start_.swap(other.column_start_);
  column_row_.swap(other.column_row_);
  perm_.swap(other.perm_);
  level_.swap(other.level_);
  std::swap(delta_[0], other.delta_[0]);
  std::swap(t_[0], other.t_[0]);
  std::swap(det_delta_[0], other.det_delta_[0]);
  std::swap(y_denominator_[0], other.y_denominator_[0]);
  std::swap(scaled_[0], other.scaled_[0]);
  std::swap(out_[0], other.out_[0]);
  std::swap(init_, other.init_);
  return *this;
}

void FractionFreeLu::Clear() {
  ClearAll(&a_);
  ClearAll(&pivot_);
  ClearAll(&scale_);
  ClearAll(&u_);
  ClearAll(&z_);
  ClearAll(&y_);
  if (init_) {
    mpz_clear(y_denominator_);
    mpz_clear(scaled_);
    mpz_clear(delta_);
    mpz_clear(t_);
    mpz_clear(det_delta_);
    mpq_clear(out_);
    init_ = false;
  }
  m_ = 0;
}

void FractionFreeLu::Reserve(Index m) {
  if (m == m_ && init_) return;
  Clear();
  m_ = m;
  const auto n = static_cast<std::size_t>(m);
  InitAll(&a_, n * n);
  InitAll(&pivot_, n + 1);
  InitAll(&scale_, n);
  InitAll(&u_, n);
  InitAll(&z_, n);
  InitAll(&y_, n);
  perm_.assign(n, 0);
  level_.assign(n, 0);
  mpz_init(delta_);
  mpz_init(t_);
  mpz_init(det_delta_);
  mpz_init(y_denominator_);
  mpz_init(scaled_);
  mpq_init(out_);
  init_ = true;
}

void FractionFreeLu::Lift(mpz_ptr x, Index from, Index to) {
  if (from == to || mpz_sgn(x) == 0) return;
  mpz_mul(x, x, &pivot_[static_cast<std::size_t>(to)]);
  mpz_divexact(x, x, &pivot_[static_cast<std::size_t>(from)]);
}

FractionFreeLu::Index FractionFreeLu::Factorize(const QMatrix& b) {
  Reserve(b.rows());
  const Index m = m_;
  // M = B S: column k times the lcm of its denominators.
  for (Index k = 0; k < m; ++k) {
    mpz_ptr s = &scale_[static_cast<std::size_t>(k)];
    mpz_set_ui(s, 1);
    for (Index i = 0; i < m; ++i)
      if (mpq_sgn(b(i, k).mpq()) != 0) mpz_lcm(s, s, mpq_denref(b(i, k).mpq()));
    for (Index i = 0; i < m; ++i) {
      const mpq_t& q = b(i, k).mpq();
      if (mpq_sgn(q) == 0) {
        mpz_set_ui(A(i, k), 0);
        continue;
      }
      mpz_divexact(A(i, k), s, mpq_denref(q));
      mpz_mul(A(i, k), A(i, k), mpq_numref(q));
    }
  }
  for (Index i = 0; i < m; ++i) {
    perm_[static_cast<std::size_t>(i)] = i;
    level_[static_cast<std::size_t>(i)] = 0;
  }
  mpz_set_ui(&pivot_[0], 1);
  for (Index k = 0; k < m; ++k) {
    // Markowitz: the nonzero of column k whose row has the fewest nonzeros left (least fill).
    Index p = -1, fewest = m + 1;
    for (Index i = k; i < m; ++i) {
      if (mpz_sgn(A(i, k)) == 0) continue;
      Index count = 0;
      for (Index c = k + 1; c < m && count < fewest; ++c) count += mpz_sgn(A(i, c)) != 0 ? 1 : 0;
      if (count < fewest) {
        fewest = count;
        p = i;
      }
    }
    if (p < 0) return k;  // column k depends on columns 0 … k−1
    if (p != k) {
      for (Index c = 0; c < m; ++c) mpz_swap(A(k, c), A(p, c));
      std::swap(perm_[static_cast<std::size_t>(k)], perm_[static_cast<std::size_t>(p)]);
      std::swap(level_[static_cast<std::size_t>(k)], level_[static_cast<std::size_t>(p)]);
    }
    // The pivot row at level k (its U row), then every row with a nonzero in column k eliminated
    // to level k + 1: M_ij ← (p_{k+1} M_ij − M_ik M_kj)/p_k; M_ik (level k) stays as L_ik.
    for (Index c = k; c < m; ++c) Lift(A(k, c), level_[static_cast<std::size_t>(k)], k);
    level_[static_cast<std::size_t>(k)] = k;
    mpz_set(&pivot_[static_cast<std::size_t>(k + 1)], A(k, k));
    mpz_srcptr next = &pivot_[static_cast<std::size_t>(k + 1)];
    mpz_srcptr prev = &pivot_[static_cast<std::size_t>(k)];
    for (Index i = k + 1; i < m; ++i) {
      if (mpz_sgn(A(i, k)) == 0) continue;
      const Index from = level_[static_cast<std::size_t>(i)];
      for (Index c = k; c < m; ++c) Lift(A(i, c), from, k);
      mpz_srcptr lik = A(i, k);
      for (Index c = k + 1; c < m; ++c) {
        mpz_ptr x = A(i, c);
        mpz_srcptr ukc = A(k, c);
        if (mpz_sgn(ukc) == 0) {
          if (mpz_sgn(x) == 0) continue;
          mpz_mul(x, x, next);
        } else {
          mpz_mul(t_, lik, ukc);
          mpz_mul(x, x, next);
          mpz_sub(x, x, t_);
        }
        mpz_divexact(x, x, prev);
      }
      level_[static_cast<std::size_t>(i)] = k + 1;
    }
  }
  return -1;
}

void FractionFreeLu::LoadRhs(const QVector& v, const std::vector<Index>* rows, bool scaled) {
  const Index m = m_;
  mpz_set_ui(delta_, 1);
  for (Index i = 0; i < m; ++i)
    if (mpq_sgn(v[i].mpq()) != 0) mpz_lcm(delta_, delta_, mpq_denref(v[i].mpq()));
  for (Index k = 0; k < m; ++k) {
    const mpq_t& q = v[rows ? (*rows)[static_cast<std::size_t>(k)] : k].mpq();
    mpz_ptr u = &u_[static_cast<std::size_t>(k)];
    if (mpq_sgn(q) == 0) {
      mpz_set_ui(u, 0);
      continue;
    }
    mpz_divexact(u, delta_, mpq_denref(q));
    mpz_mul(u, u, mpq_numref(q));
    if (scaled) mpz_mul(u, u, &scale_[static_cast<std::size_t>(k)]);
  }
}

void FractionFreeLu::Eliminate(bool transposed) {
  const Index m = m_;
  // L entry (i, k), i > k, and U entry (k, j), j > k, of M (or of N = Mᵀ Pᵀ: L_N = Uᵀ, U_N = Lᵀ).
  auto lower = [&](Index i, Index k) { return transposed ? A(k, i) : A(i, k); };
  auto upper = [&](Index k, Index j) { return transposed ? A(j, k) : A(k, j); };
  for (Index i = 0; i < m; ++i) level_[static_cast<std::size_t>(i)] = 0;
  for (Index k = 0; k < m; ++k) {
    mpz_ptr uk = &u_[static_cast<std::size_t>(k)];
    Lift(uk, level_[static_cast<std::size_t>(k)], k);
    level_[static_cast<std::size_t>(k)] = k;
    if (mpz_sgn(uk) == 0) continue;
    mpz_srcptr next = &pivot_[static_cast<std::size_t>(k + 1)];
    mpz_srcptr prev = &pivot_[static_cast<std::size_t>(k)];
    for (Index i = k + 1; i < m; ++i) {
      mpz_srcptr lik = lower(i, k);
      if (mpz_sgn(lik) == 0) continue;
      mpz_ptr ui = &u_[static_cast<std::size_t>(i)];
      Lift(ui, level_[static_cast<std::size_t>(i)], k);
      mpz_mul(t_, lik, uk);
      mpz_mul(ui, ui, next);
      mpz_sub(ui, ui, t_);
      mpz_divexact(ui, ui, prev);
      level_[static_cast<std::size_t>(i)] = k + 1;
    }
  }
  // Row k of the eliminated system at level k: Σ_{j≥k} U_kj z_j = u_k; Z = det·z is integral.
  mpz_srcptr det = &pivot_[static_cast<std::size_t>(m)];
  for (Index k = m - 1; k >= 0; --k) {
    mpz_ptr zk = &z_[static_cast<std::size_t>(k)];
    mpz_mul(zk, det, &u_[static_cast<std::size_t>(k)]);
    for (Index j = k + 1; j < m; ++j) {
      mpz_srcptr ukj = upper(k, j);
      mpz_srcptr zj = &z_[static_cast<std::size_t>(j)];
      if (mpz_sgn(ukj) == 0 || mpz_sgn(zj) == 0) continue;
      mpz_submul(zk, ukj, zj);
    }
    mpz_divexact(zk, zk, &pivot_[static_cast<std::size_t>(k + 1)]);
  }
}

void FractionFreeLu::Solve(QVector& v) {
  // B x = v ⇔ M (S⁻¹x δ) = V: x = S Z/(det·δ).
  LoadRhs(v, &perm_, false);
  Eliminate(false);
  mpz_mul(det_delta_, &pivot_[static_cast<std::size_t>(m_)], delta_);
  for (Index k = 0; k < m_; ++k) {
    mpz_srcptr zk = &z_[static_cast<std::size_t>(k)];
    if (mpz_sgn(zk) == 0) {
      v[k] = Q(0);
      continue;
    }
    mpz_mul(mpq_numref(out_), zk, &scale_[static_cast<std::size_t>(k)]);
    mpz_set(mpq_denref(out_), det_delta_);
    mpq_canonicalize(out_);
    v[k] = Q(out_);
  }
}

void FractionFreeLu::SolveTransposed(QVector& v) {
  // Bᵀy = v ⇔ Mᵀy = S v = C/δ ⇔ N (P y) = C with N = Mᵀ Pᵀ: y_{perm_k} = W_k/(det·δ).
  LoadRhs(v, nullptr, true);
  Eliminate(true);
  mpz_mul(det_delta_, &pivot_[static_cast<std::size_t>(m_)], delta_);
  for (Index k = 0; k < m_; ++k) {
    mpz_srcptr wk = &z_[static_cast<std::size_t>(k)];
    const Index row = perm_[static_cast<std::size_t>(k)];
    if (mpz_sgn(wk) == 0) {
      v[row] = Q(0);
      continue;
    }
    mpz_set(mpq_numref(out_), wk);
    mpz_set(mpq_denref(out_), det_delta_);
    mpq_canonicalize(out_);
    v[row] = Q(out_);
  }
  for (Index k = 0; k < m_; ++k)
    mpz_set(&y_[static_cast<std::size_t>(perm_[static_cast<std::size_t>(k)])], &z_[static_cast<std::size_t>(k)]);
  mpz_set(y_denominator_, det_delta_);
}

void FractionFreeLu::CopyColumns(const FractionFreeLu& other) {
  ClearAll(&column_value_);
  ClearAll(&column_scale_);
  column_start_ = other.column_start_;
  column_row_ = other.column_row_;
  InitAll(&column_value_, other.column_value_.size());
  InitAll(&column_scale_, other.column_scale_.size());
  for (std::size_t p = 0; p < column_value_.size(); ++p) mpz_set(&column_value_[p], &other.column_value_[p]);
  for (std::size_t j = 0; j < column_scale_.size(); ++j) mpz_set(&column_scale_[j], &other.column_scale_[j]);
}

void FractionFreeLu::SetColumns(const std::vector<Index>& col_start, const std::vector<Index>& row_index,
                                const std::vector<Q>& value) {
  ClearAll(&column_value_);
  ClearAll(&column_scale_);
  column_start_ = col_start;
  column_row_ = row_index;
  const std::size_t n = col_start.empty() ? 0 : col_start.size() - 1;
  InitAll(&column_value_, value.size());
  InitAll(&column_scale_, n);
  for (std::size_t j = 0; j < n; ++j) {
    mpz_ptr s = &column_scale_[j];
    mpz_set_ui(s, 1);
    const auto first = static_cast<std::size_t>(col_start[j]), last = static_cast<std::size_t>(col_start[j + 1]);
    for (std::size_t p = first; p < last; ++p) mpz_lcm(s, s, mpq_denref(value[p].mpq()));
    for (std::size_t p = first; p < last; ++p) {
      mpz_divexact(&column_value_[p], s, mpq_denref(value[p].mpq()));
      mpz_mul(&column_value_[p], &column_value_[p], mpq_numref(value[p].mpq()));
    }
  }
}

void FractionFreeLu::ColumnTimesY(Index j) {
  mpz_set_ui(t_, 0);
  const auto first = static_cast<std::size_t>(column_start_[static_cast<std::size_t>(j)]);
  const auto last = static_cast<std::size_t>(column_start_[static_cast<std::size_t>(j) + 1]);
  for (std::size_t p = first; p < last; ++p) {
    mpz_srcptr y = &y_[static_cast<std::size_t>(column_row_[p])];
    if (mpz_sgn(y) != 0) mpz_addmul(t_, &column_value_[p], y);
  }
}

int FractionFreeLu::ReducedCostSign(const Q& c, Index j) {
  ColumnTimesY(j);
  if (mpz_sgn(t_) == 0) return mpq_sgn(c.mpq());
  // sign((c_num·s_j·D − c_den·t)/(c_den·s_j·D)) with c_den, s_j > 0: sign of the numerator times sign(D).
  mpz_mul(scaled_, &column_scale_[static_cast<std::size_t>(j)], y_denominator_);
  mpz_mul(mpq_numref(out_), mpq_numref(c.mpq()), scaled_);
  mpz_submul(mpq_numref(out_), mpq_denref(c.mpq()), t_);
  return mpz_sgn(mpq_numref(out_)) * mpz_sgn(y_denominator_);
}

FractionFreeLu::Q FractionFreeLu::ReducedCost(const Q& c, Index j) {
  // A_jᵀy = t/(s_j·D) with t = Σ_p column_value_p·y_row(p): c − that = (c_num·s_j·D − c_den·t)/(c_den·s_j·D).
  ColumnTimesY(j);
  if (mpz_sgn(t_) == 0) return c;
  mpz_mul(scaled_, &column_scale_[static_cast<std::size_t>(j)], y_denominator_);
  mpz_mul(mpq_numref(out_), mpq_numref(c.mpq()), scaled_);
  mpz_submul(mpq_numref(out_), mpq_denref(c.mpq()), t_);
  mpz_mul(mpq_denref(out_), mpq_denref(c.mpq()), scaled_);
  mpq_canonicalize(out_);
  return Q(out_);
}

}  // namespace internal
}  // namespace polystance
