// Fraction-free Bareiss factorization and solves of an exact basis, block by block (LPX-013,
// LPX-016); see the header for the algebra.

#include "lp_exact/fraction_free_lu.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <numeric>

namespace polystance {
namespace internal {

namespace {

std::size_t Sz(Eigen::Index i) { return static_cast<std::size_t>(i); }

// Divides den and every entry(k), k < count, by g = gcd(den, entry(0), entry(1), …) > 0: the
// fractions entry(k)/den keep their values over a shorter common denominator.
template <class Entry>
void DivideByCommonFactor(mpz_ptr den, Eigen::Index count, Entry entry, mpz_ptr g) {
  mpz_abs(g, den);
  for (Eigen::Index k = 0; k < count && mpz_cmp_ui(g, 1) != 0; ++k)
    if (mpz_sgn(entry(k)) != 0) mpz_gcd(g, g, entry(k));
  if (mpz_cmp_ui(g, 1) == 0) return;
  mpz_divexact(den, den, g);
  for (Eigen::Index k = 0; k < count; ++k)
    if (mpz_sgn(entry(k)) != 0) mpz_divexact(entry(k), entry(k), g);
}

}  // namespace

void FractionFreeLu::Reserve(Index m) {
  if (m == m_ && !piv_.empty()) return;
  m_ = m;
  const std::size_t n = Sz(m), n1 = n + 1;
  a_.resize(n * n);
  original_.resize(n * n);
  for (auto* v : {&piv_, &scale_, &u_, &z_, &c_, &g_, &w_, &y_, &y_den_, &sums_}) v->resize(n1);
  pattern_start_.assign(n1, 0);
  pattern_row_.assign(n * n, 0);
  chain_den_.resize(n1 + 1);
  approx_y_.assign(n1, 0.0);
  stamp_.assign(n1, 0);
  greedy_.assign(n1, 0);
  for (auto* v : {&count_, &order_, &parent_, &size_, &root_block_, &col_block_, &step_of_row_, &cursor_, &ecol_,
                  &step_of_position_, &chain_of_step_,
                  &prow_, &level_, &glevel_, &block_of_row_, &touched_})
    v->assign(n1, 0);
  for (auto* v : {&chain_step_begin_, &chain_step_end_, &chain_row_begin_, &chain_row_end_}) v->assign(n1 + 1, 0);
  rows_.assign(2 * n1, 0);
  mark_.assign(n1, 0);
  y_block_nonzero_.assign(n1, 0);
}

mpz_srcptr FractionFreeLu::Divisor(Index level, Index begin) const {
  return level == begin ? nullptr : piv_[Sz(level - 1)].get();
}

void FractionFreeLu::Lift(mpz_ptr x, Index from, Index to, Index begin) {
  if (from == to || mpz_sgn(x) == 0) return;
  mpz_mul(x, x, piv_[Sz(to - 1)].get());  // to > from ≥ begin
  if (from != begin) mpz_divexact(x, x, piv_[Sz(from - 1)].get());
}

void FractionFreeLu::Eliminate(mpz_ptr x, mpz_srcptr l, mpz_srcptr source, mpz_srcptr pivot, mpz_srcptr divisor) {
  mpz_mul(t_.get(), l, source);
  mpz_mul(x, x, pivot);
  mpz_sub(x, x, t_.get());
  if (divisor) mpz_divexact(x, x, divisor);
}

// The border: k ∈ [0, min(8, m/4)] of the min(16, m/2) densest columns, minimizing the elimination
// cost model Σ_j r_j²(r_j + k) + m·k³ over the components j of the other columns (union-find on
// rows; columns are added back in an order, so the components of every k come from one pass).
FractionFreeLu::Index FractionFreeLu::FindBlocks(const QMatrix& b) {
  const Index m = m_;
  Index nnz = 0;
  for (Index k = 0; k < m; ++k) {
    pattern_start_[Sz(k)] = nnz;
    for (Index i = 0; i < m; ++i)
      if (mpq_sgn(b(i, k).mpq()) != 0) pattern_row_[Sz(nnz++)] = i;
    count_[Sz(k)] = nnz - pattern_start_[Sz(k)];
  }
  pattern_start_[Sz(m)] = nnz;
  for (Index k = 0; k < m; ++k)
    if (count_[Sz(k)] == 0) return k;  // a zero column: dependent before any pivot
  for (Index k = 0; k < m; ++k) order_[Sz(k)] = k;
  std::sort(order_.begin(), order_.begin() + m, [&](Index x, Index y) {
    return count_[Sz(x)] > count_[Sz(y)] || (count_[Sz(x)] == count_[Sz(y)] && x < y);
  });
  auto find = [&](Index i) {
    while (parent_[Sz(i)] != i) {
      parent_[Sz(i)] = parent_[Sz(parent_[Sz(i)])];
      i = parent_[Sz(i)];
    }
    return i;
  };
  auto unite = [&](Index position) {
    const Index first = pattern_start_[Sz(position)], last = pattern_start_[Sz(position) + 1];
    if (first == last) return;
    const Index root = find(pattern_row_[Sz(first)]);
    for (Index p = first + 1; p < last; ++p) {
      const Index r = find(pattern_row_[Sz(p)]);
      if (r != root) parent_[Sz(r)] = root;
    }
  };
  auto reset = [&] {
    for (Index i = 0; i < m; ++i) parent_[Sz(i)] = i;
  };
  const Index max_border = m >= 8 ? std::min<Index>(8, m / 4) : 0;
  const Index candidates = m >= 8 ? std::min<Index>(16, m / 2) : 0;
  Index border = 0;
  double best = std::numeric_limits<double>::infinity();
  // The cost model with the current components and a border of k columns.
  auto consider = [&](Index k_border) {
    for (Index i = 0; i < m; ++i) size_[Sz(i)] = 0;
    for (Index i = 0; i < m; ++i) ++size_[Sz(find(i))];
    const double k = static_cast<double>(k_border);
    double cost = static_cast<double>(m) * k * k * k;  // the Schur rows carry whole blocks' minors
    for (Index i = 0; i < m; ++i)
      if (size_[Sz(i)] > 0) {
        const double r = static_cast<double>(size_[Sz(i)]);
        cost += r * r * (r + k);
      }
    if (cost <= best) {  // ties: the smaller border (considered later)
      best = cost;
      border = k_border;
    }
  };
  // Two orders of the candidates (the densest columns), the border of k being order_[0…k):
  // (a) by nonzeros, and (b) greedy — all others joined, the candidates are added back one by one,
  // each time the one touching the fewest current components (a column inside a block touches one,
  // a border column several: c' in the robust LP even when zeros make generators denser than it),
  // so what is left out is the most linking. The cheaper of the two by the cost model is kept.
  reset();
  for (Index idx = m - 1; idx >= 0; --idx) {
    unite(order_[Sz(idx)]);
    if (idx <= max_border) consider(idx);
  }
  const Index border_a = border;
  const double best_a = best;
  for (Index c = 0; c < m; ++c) greedy_[Sz(c)] = order_[Sz(c)];
  best = std::numeric_limits<double>::infinity();
  reset();
  for (Index idx = candidates; idx < m; ++idx) unite(greedy_[Sz(idx)]);
  Index stamp = 0;
  for (Index left = candidates; left > 0; --left) {
    if (left <= max_border) consider(left);
    Index pick = 0, fewest = m + 1;
    for (Index c = 0; c < left; ++c) {
      const Index position = greedy_[Sz(c)];
      ++stamp;
      Index touched = 0;
      for (Index p = pattern_start_[Sz(position)]; p < pattern_start_[Sz(position) + 1]; ++p) {
        const Index root = find(pattern_row_[Sz(p)]);
        if (stamp_[Sz(root)] != stamp) {
          stamp_[Sz(root)] = stamp;
          ++touched;
        }
      }
      if (touched <= fewest) {  // ties: the sparser (later)
        fewest = touched;
        pick = c;
      }
    }
    std::swap(greedy_[Sz(pick)], greedy_[Sz(left - 1)]);
    unite(greedy_[Sz(left - 1)]);
  }
  consider(0);
  if (best < best_a) {
    for (Index c = 0; c < m; ++c) order_[Sz(c)] = greedy_[Sz(c)];
  } else {
    border = border_a;
  }
  reset();
  for (Index idx = border; idx < m; ++idx) unite(order_[Sz(idx)]);
  for (Index k = 0; k < m; ++k) col_block_[Sz(k)] = -1;
  for (Index i = 0; i < m; ++i) root_block_[Sz(i)] = -1;
  // Blocks numbered by their first column (the basis's sparsity order), then the rows no column
  // outside the border reaches, one block each (they have no columns: all their rows are Schur rows).
  Index blocks = 0;
  for (Index k = 0; k < m; ++k) {
    if (std::find(order_.begin(), order_.begin() + border, k) != order_.begin() + border) continue;
    const Index root = find(pattern_row_[Sz(pattern_start_[Sz(k)])]);
    if (root_block_[Sz(root)] < 0) root_block_[Sz(root)] = blocks++;
    col_block_[Sz(k)] = root_block_[Sz(root)];
  }
  for (Index i = 0; i < m; ++i) {
    const Index root = find(i);
    if (root_block_[Sz(root)] < 0) root_block_[Sz(root)] = blocks++;
    block_of_row_[Sz(i)] = root_block_[Sz(root)];
  }
  num_blocks_ = blocks;
  border_ = border;
  // Chains 0…blocks−1: the blocks' steps and rows, in block order; chain `blocks`: the border.
  for (Index j = 0; j <= blocks; ++j) size_[Sz(j)] = cursor_[Sz(j)] = 0;  // columns, rows per block
  for (Index k = 0; k < m; ++k)
    if (col_block_[Sz(k)] >= 0) ++size_[Sz(col_block_[Sz(k)])];
  for (Index i = 0; i < m; ++i) ++cursor_[Sz(block_of_row_[Sz(i)])];
  Index step = 0, row = 0;
  for (Index j = 0; j < blocks; ++j) {
    chain_step_begin_[Sz(j)] = step;
    chain_step_end_[Sz(j)] = step += size_[Sz(j)];
    chain_row_begin_[Sz(j)] = row;
    chain_row_end_[Sz(j)] = row += cursor_[Sz(j)];
  }
  chain_step_begin_[Sz(blocks)] = m - border;
  chain_step_end_[Sz(blocks)] = m;
  chain_row_begin_[Sz(blocks)] = chain_row_end_[Sz(blocks)] = m;  // filled as the blocks end
  for (Index j = 0; j < blocks; ++j) {
    size_[Sz(j)] = chain_step_begin_[Sz(j)];
    cursor_[Sz(j)] = chain_row_begin_[Sz(j)];
  }
  Index next_border = m - border;
  for (Index k = 0; k < m; ++k) {
    const Index j = col_block_[Sz(k)];
    ecol_[Sz(j >= 0 ? size_[Sz(j)]++ : next_border++)] = k;
  }
  for (Index i = 0; i < m; ++i) rows_[Sz(cursor_[Sz(block_of_row_[Sz(i)])]++)] = i;
  for (Index c = 0; c <= blocks; ++c)
    for (Index st = chain_step_begin_[Sz(c)]; st < chain_step_end_[Sz(c)]; ++st) chain_of_step_[Sz(st)] = c;
  for (Index st = 0; st < m; ++st) step_of_position_[Sz(ecol_[Sz(st)])] = st;
  return -1;
}

FractionFreeLu::Index FractionFreeLu::Factorize(const QMatrix& b) {
  Reserve(b.rows());
  const Index m = m_;
  pivots_ = 0;
  num_blocks_ = border_ = 0;
  for (Index i = 0; i < m; ++i) prow_[Sz(i)] = i;
  if (m == 0) return -1;
  if (const Index zero = FindBlocks(b); zero >= 0) return zero;  // no pivot taken
  // M = B S by elimination column: column s is b's column ecol_[s] times the lcm of its
  // denominators; original_ keeps M's nonzeros (for the transposed solve).
  for (Index s = 0; s < m; ++s) {
    const Index k = ecol_[Sz(s)];
    mpz_ptr scale = scale_[Sz(s)].get();
    mpz_set_ui(scale, 1);
    for (Index i = 0; i < m; ++i) mpz_set_ui(A(i, s), 0);
    const Index first = pattern_start_[Sz(k)], last = pattern_start_[Sz(k) + 1];
    for (Index p = first; p < last; ++p) mpz_lcm(scale, scale, mpq_denref(b(pattern_row_[Sz(p)], k).mpq()));
    for (Index p = first; p < last; ++p) {
      const Index i = pattern_row_[Sz(p)];
      const mpq_t& q = b(i, k).mpq();
      mpz_divexact(A(i, s), scale, mpq_denref(q));
      mpz_mul(A(i, s), A(i, s), mpq_numref(q));
      mpz_set(original_[Sz(p)].get(), A(i, s));
    }
  }
  const Index blocks = num_blocks_;
  for (Index j = 0; j < blocks; ++j)
    for (Index q = chain_row_begin_[Sz(j)]; q < chain_row_end_[Sz(j)]; ++q)
      level_[Sz(rows_[Sz(q)])] = chain_step_begin_[Sz(j)];
  Index dependent = -1;
  for (Index c = 0; c <= blocks; ++c) {
    if (c == blocks) {
      for (Index q = m; q < chain_row_end_[Sz(blocks)]; ++q) level_[Sz(rows_[Sz(q)])] = m - border_;
    }
    if (!EliminateChain(c, &dependent)) return Dependent(c, dependent);
    if (c < blocks) {
      // The block's rows without a pivot join the border's elimination.
      const Index pivots = chain_step_end_[Sz(c)] - chain_step_begin_[Sz(c)];
      for (Index q = chain_row_begin_[Sz(c)] + pivots; q < chain_row_end_[Sz(c)]; ++q)
        rows_[Sz(chain_row_end_[Sz(blocks)]++)] = rows_[Sz(q)];
    }
  }
  pivots_ = m;
  for (Index s = 0; s < m; ++s) step_of_row_[Sz(prow_[Sz(s)])] = s;
  return -1;
}

bool FractionFreeLu::EliminateChain(Index c, Index* dependent_step) {
  const Index m = m_;
  const bool is_block = c < num_blocks_;
  const Index sb = chain_step_begin_[Sz(c)], se = chain_step_end_[Sz(c)];
  const Index rb = chain_row_begin_[Sz(c)], re = chain_row_end_[Sz(c)];
  const Index border_begin = is_block ? m - border_ : m;  // a block carries the border columns
  // Columns of the chain after s, then the border: [s + 1, se) ∪ [border_begin, m).
  auto for_columns = [&](Index from, auto&& f) {
    for (Index col = from; col < se; ++col) f(col);
    for (Index col = border_begin; col < m; ++col) f(col);
  };
  for (Index s = sb; s < se; ++s) {
    const Index slot = rb + (s - sb);
    // Markowitz: the nonzero of column s whose row has the fewest nonzeros left (least fill).
    Index best = -1, fewest = m + 1;
    for (Index q = slot; q < re; ++q) {
      const Index i = rows_[Sz(q)];
      if (mpz_sgn(A(i, s)) == 0) continue;
      Index count = 0;
      for_columns(s + 1, [&](Index col) { count += mpz_sgn(A(i, col)) != 0 ? 1 : 0; });
      if (count < fewest) {
        fewest = count;
        best = q;
      }
    }
    if (best < 0) {
      *dependent_step = s;
      return false;
    }
    std::swap(rows_[Sz(slot)], rows_[Sz(best)]);
    const Index p = rows_[Sz(slot)];
    prow_[Sz(s)] = p;
    // The pivot row at level s (its U row); every later row with a nonzero in column s to level
    // s + 1: M_ic ← (p_s M_ic − M_is M_pc)/P(s); M_is (level s) stays as L_is.
    const Index from_p = level_[Sz(p)];
    Lift(A(p, s), from_p, s, sb);
    for_columns(s + 1, [&](Index col) { Lift(A(p, col), from_p, s, sb); });
    level_[Sz(p)] = s;
    mpz_set(piv_[Sz(s)].get(), A(p, s));
    mpz_srcptr pivot = piv_[Sz(s)].get();
    mpz_srcptr divisor = Divisor(s, sb);
    for (Index q = slot + 1; q < re; ++q) {
      const Index i = rows_[Sz(q)];
      if (mpz_sgn(A(i, s)) == 0) continue;
      const Index from = level_[Sz(i)];
      Lift(A(i, s), from, s, sb);
      for_columns(s + 1, [&](Index col) { Lift(A(i, col), from, s, sb); });
      mpz_srcptr lis = A(i, s);
      for_columns(s + 1, [&](Index col) {
        mpz_ptr x = A(i, col);
        mpz_srcptr upc = A(p, col);
        if (mpz_sgn(upc) == 0) {
          if (mpz_sgn(x) == 0) return;
          mpz_mul(x, x, pivot);
        } else {
          mpz_mul(t_.get(), lis, upc);
          mpz_mul(x, x, pivot);
          mpz_sub(x, x, t_.get());
        }
        if (divisor) mpz_divexact(x, x, divisor);
      });
      level_[Sz(i)] = s + 1;
    }
  }
  // The rows without a pivot: their border entries at the block's last level, det(D_j)·(Schur row).
  for (Index q = rb + (se - sb); q < re; ++q) {
    const Index i = rows_[Sz(q)];
    for (Index col = border_begin; col < m; ++col) Lift(A(i, col), level_[Sz(i)], se, sb);
    level_[Sz(i)] = se;
  }
  return true;
}

FractionFreeLu::Index FractionFreeLu::Dependent(Index c, Index step) {
  // Pivots were taken at steps 0…step−1 (chains are contiguous in step order). The unpivoted
  // rows: chain c's own, the earlier blocks' rows already passed to the border, the later chains'.
  pivots_ = step;
  const Index sb = chain_step_begin_[Sz(c)];
  Index next = step;
  for (Index q = chain_row_begin_[Sz(c)] + (step - sb); q < chain_row_end_[Sz(c)]; ++q) prow_[Sz(next++)] = rows_[Sz(q)];
  if (c < num_blocks_) {
    for (Index q = m_; q < chain_row_end_[Sz(num_blocks_)]; ++q) prow_[Sz(next++)] = rows_[Sz(q)];
    for (Index j = c + 1; j < num_blocks_; ++j)
      for (Index q = chain_row_begin_[Sz(j)]; q < chain_row_end_[Sz(j)]; ++q) prow_[Sz(next++)] = rows_[Sz(q)];
  }
  return ecol_[Sz(step)];
}

void FractionFreeLu::ForwardChain(Index c) {
  const Index sb = chain_step_begin_[Sz(c)], se = chain_step_end_[Sz(c)];
  const Index rb = chain_row_begin_[Sz(c)], re = chain_row_end_[Sz(c)];
  for (Index s = sb; s < se; ++s) {
    const Index slot = rb + (s - sb);
    const Index p = prow_[Sz(s)];
    mpz_ptr up = Z(u_, p);
    Lift(up, level_[Sz(p)], s, sb);
    level_[Sz(p)] = s;
    if (mpz_sgn(up) == 0) continue;
    mpz_srcptr pivot = piv_[Sz(s)].get();
    mpz_srcptr divisor = Divisor(s, sb);
    for (Index q = slot + 1; q < re; ++q) {
      const Index i = rows_[Sz(q)];
      mpz_srcptr lis = A(i, s);
      if (mpz_sgn(lis) == 0) continue;
      mpz_ptr ui = Z(u_, i);
      Lift(ui, level_[Sz(i)], s, sb);
      Eliminate(ui, lis, up, pivot, divisor);
      level_[Sz(i)] = s + 1;
    }
  }
  for (Index q = rb + (se - sb); q < re; ++q) {
    const Index i = rows_[Sz(q)];
    Lift(Z(u_, i), level_[Sz(i)], se, sb);
    level_[Sz(i)] = se;
  }
}

void FractionFreeLu::Solve(QVector& v) {
  SolveKept(v);
  for (Index k = 0; k < m_; ++k) v[k] = SolutionValue(k);
}

void FractionFreeLu::SolveKept(const QVector& v) {
  // B x = v ⇔ M X = V with X = δ S⁻¹x, V = δ v.
  const Index m = m_, blocks = num_blocks_, border_begin = m - border_;
  mpz_ptr delta = delta_.get();
  mpz_set_ui(delta, 1);
  for (Index i = 0; i < m; ++i)
    if (mpq_sgn(v[i].mpq()) != 0) mpz_lcm(delta, delta, mpq_denref(v[i].mpq()));
  for (Index i = 0; i < m; ++i) {
    const mpq_t& q = v[i].mpq();
    mpz_ptr u = Z(u_, i);
    if (mpq_sgn(q) == 0) {
      mpz_set_ui(u, 0);
    } else {
      mpz_divexact(u, delta, mpq_denref(q));
      mpz_mul(u, u, mpq_numref(q));
    }
  }
  for (Index j = 0; j < blocks; ++j) {
    for (Index q = chain_row_begin_[Sz(j)]; q < chain_row_end_[Sz(j)]; ++q)
      level_[Sz(rows_[Sz(q)])] = chain_step_begin_[Sz(j)];
    ForwardChain(j);
  }
  for (Index q = m; q < chain_row_end_[Sz(blocks)]; ++q) level_[Sz(rows_[Sz(q)])] = border_begin;
  ForwardChain(blocks);
  // The border: Z_e = det(S̃)·X_e, Bareiss back substitution on the pivot rows at their levels.
  mpz_ptr det_s = det_.get();
  mpz_set_ui(det_s, 1);
  if (border_ > 0) mpz_set(det_s, piv_[Sz(m - 1)].get());
  for (Index s = m - 1; s >= border_begin; --s) {
    const Index p = prow_[Sz(s)];
    mpz_ptr zs = Z(z_, s);
    mpz_mul(zs, det_s, Z(u_, p));
    for (Index col = s + 1; col < m; ++col)
      if (mpz_sgn(A(p, col)) != 0 && mpz_sgn(Z(z_, col)) != 0) mpz_submul(zs, A(p, col), Z(z_, col));
    mpz_divexact(zs, zs, piv_[Sz(s)].get());
  }
  // X_E = Z_E/det_S in lowest common terms: q = det_S/g, P_E = Z_E/g, g = gcd(det_S, Z_E). The
  // vertex's denominator q is far shorter than det_S (wall_push: ≈ 200 of ≈ 1700 bits), and
  // the blocks below then carry q instead of det_S.
  ReduceBorder(z_, det_s);
  // Block j: Y_s = (det_j·(q·u_p − Σ_e U_pe P_e) − Σ_{c>s} U_pc Y_c)/p_s = det_j·q·X_s.
  for (Index j = 0; j < blocks; ++j) {
    const Index sb = chain_step_begin_[Sz(j)], se = chain_step_end_[Sz(j)];
    if (se == sb) continue;
    mpz_srcptr det_j = piv_[Sz(se - 1)].get();
    for (Index s = se - 1; s >= sb; --s) {
      const Index p = prow_[Sz(s)];
      mpz_ptr t = t2_.get();
      mpz_mul(t, det_s, Z(u_, p));
      for (Index col = border_begin; col < m; ++col)
        if (mpz_sgn(A(p, col)) != 0 && mpz_sgn(Z(z_, col)) != 0) mpz_submul(t, A(p, col), Z(z_, col));
      mpz_ptr zs = Z(z_, s);
      mpz_mul(zs, det_j, t);
      for (Index col = s + 1; col < se; ++col)
        if (mpz_sgn(A(p, col)) != 0 && mpz_sgn(Z(z_, col)) != 0) mpz_submul(zs, A(p, col), Z(z_, col));
      mpz_divexact(zs, zs, piv_[Sz(s)].get());
    }
  }
  // x at position ecol_s = s_s·Z_s/den_c, den_c = det_j·q·δ (det_j = 1 on the border), den_c > 0.
  for (Index c = 0; c <= blocks; ++c) {
    const Index sb = chain_step_begin_[Sz(c)], se = chain_step_end_[Sz(c)];
    if (se == sb) continue;
    mpz_ptr den = Z(chain_den_, c);
    mpz_mul(den, det_s, delta);
    if (c < blocks) mpz_mul(den, den, piv_[Sz(se - 1)].get());
    if (mpz_sgn(den) < 0) {
      mpz_neg(den, den);
      for (Index s = sb; s < se; ++s) mpz_neg(Z(z_, s), Z(z_, s));
    }
  }
}

FractionFreeLu::Q FractionFreeLu::SolutionValue(Index position) {
  const Index s = step_of_position_[Sz(position)];
  mpz_srcptr zs = Z(z_, s);
  if (mpz_sgn(zs) == 0) return Q(0);
  mpq_ptr out = out_.get();
  mpz_mul(mpq_numref(out), zs, scale_[Sz(s)].get());
  mpz_set(mpq_denref(out), Z(chain_den_, chain_of_step_[Sz(s)]));
  mpq_canonicalize(out);
  return Q(out);
}

int FractionFreeLu::SolutionSign(Index position, const Q& bound) {
  // sign(s·Z/den − p/q) = sign(s·Z·q − p·den) with den, q > 0: no gcd.
  const Index s = step_of_position_[Sz(position)];
  mpz_ptr t = t_.get();
  mpz_mul(t, Z(z_, s), scale_[Sz(s)].get());
  mpz_mul(t, t, mpq_denref(bound.mpq()));
  mpz_submul(t, mpq_numref(bound.mpq()), Z(chain_den_, chain_of_step_[Sz(s)]));
  return mpz_sgn(t);
}

void FractionFreeLu::ReduceBorder(std::vector<Integer>& v, mpz_ptr det) {
  const Index begin = m_ - border_;
  DivideByCommonFactor(det, border_, [&](Index k) { return Z(v, begin + k); }, scaled_.get());
}

void FractionFreeLu::SolveChainTransposed(Index c, std::vector<Integer>& g) {
  // N = D_cᵀ (pivot order) has the Bareiss factors L_N = Uᵀ (U_ks = A(prow_k, s)) and
  // U_N = Lᵀ (L_sk = A(prow_s, k)) with the same pivots.
  const Index sb = chain_step_begin_[Sz(c)], se = chain_step_end_[Sz(c)];
  if (se == sb) return;
  for (Index s = sb; s < se; ++s) glevel_[Sz(s)] = sb;
  for (Index k = sb; k < se; ++k) {
    mpz_ptr gk = Z(g, k);
    Lift(gk, glevel_[Sz(k)], k, sb);
    glevel_[Sz(k)] = k;
    if (mpz_sgn(gk) == 0) continue;
    const Index pk = prow_[Sz(k)];
    mpz_srcptr pivot = piv_[Sz(k)].get();
    mpz_srcptr divisor = Divisor(k, sb);
    for (Index i = k + 1; i < se; ++i) {
      mpz_srcptr l = A(pk, i);
      if (mpz_sgn(l) == 0) continue;
      mpz_ptr gi = Z(g, i);
      Lift(gi, glevel_[Sz(i)], k, sb);
      Eliminate(gi, l, gk, pivot, divisor);
      glevel_[Sz(i)] = k + 1;
    }
  }
  mpz_srcptr det = piv_[Sz(se - 1)].get();
  for (Index k = se - 1; k >= sb; --k) {
    mpz_ptr gk = Z(g, k);
    mpz_mul(gk, gk, det);
    for (Index i = k + 1; i < se; ++i) {
      mpz_srcptr l = A(prow_[Sz(i)], k);
      if (mpz_sgn(l) != 0 && mpz_sgn(Z(g, i)) != 0) mpz_submul(gk, l, Z(g, i));
    }
    mpz_divexact(gk, gk, piv_[Sz(k)].get());
  }
}

void FractionFreeLu::SolveTransposed(QVector& v) {
  // Bᵀy = v ⇔ Mᵀ Y = C with C = δ S v, Y = δ y. Block columns touch only their block's rows:
  // D_jᵀ Y_Pj + F_jᵀ Y_Rj = C_j, and the border Σ_j (E_jᵀ Y_Pj + G_jᵀ Y_Rj) = C_E.
  const Index m = m_, blocks = num_blocks_, border_begin = m - border_;
  mpz_ptr delta = delta_.get();
  mpz_set_ui(delta, 1);
  for (Index k = 0; k < m; ++k)
    if (mpq_sgn(v[k].mpq()) != 0) mpz_lcm(delta, delta, mpq_denref(v[k].mpq()));
  for (Index s = 0; s < m; ++s) {  // c_ ← C by step
    const mpq_t& q = v[ecol_[Sz(s)]].mpq();
    mpz_ptr cs = Z(c_, s);
    if (mpq_sgn(q) == 0) {
      mpz_set_ui(cs, 0);
      continue;
    }
    mpz_divexact(cs, delta, mpq_denref(q));
    mpz_mul(cs, cs, mpq_numref(q));
    mpz_mul(cs, cs, scale_[Sz(s)].get());
  }
  auto det_of = [&](Index j) -> mpz_srcptr {
    const Index se = chain_step_end_[Sz(j)];
    return se > chain_step_begin_[Sz(j)] ? piv_[Sz(se - 1)].get() : nullptr;  // nullptr: 1
  };
  // ω_j = det_j·D_j⁻ᵀ C_j into w_ (by step).
  for (Index j = 0; j < blocks; ++j) {
    y_block_nonzero_[Sz(j)] = 0;
    for (Index s = chain_step_begin_[Sz(j)]; s < chain_step_end_[Sz(j)]; ++s) {
      mpz_set(Z(w_, s), Z(c_, s));
      if (mpz_sgn(Z(c_, s)) != 0) y_block_nonzero_[Sz(j)] = 1;
    }
    if (y_block_nonzero_[Sz(j)]) SolveChainTransposed(j, w_);
  }
  // The border: S̃ᵀŷ = H, H = C_E − Σ_j E_jᵀ ω_j/det_j, accumulated as g_/den (g_ by border step),
  // then ζ = det_S·S̃⁻ᵀ(den·H), ŷ = ζ/(det_S·den), and y_r = det_j(r)·ŷ_r on the Schur rows.
  mpz_ptr den = den_.get();
  mpz_set_ui(den, 1);
  mpz_ptr det_s = det_.get();
  mpz_set_ui(det_s, 1);
  if (border_ > 0) {
    for (Index e = border_begin; e < m; ++e) mpz_set(Z(g_, e), Z(c_, e));
    for (Index j = 0; j < blocks; ++j) {
      if (!y_block_nonzero_[Sz(j)]) continue;
      const Index sb = chain_step_begin_[Sz(j)], se = chain_step_end_[Sz(j)];
      bool any = false;
      for (Index e = border_begin; e < m; ++e) {  // u_[e] ← (E_jᵀ ω_j)_e
        mpz_ptr t = Z(u_, e);
        mpz_set_ui(t, 0);
        const Index k = ecol_[Sz(e)];
        for (Index p = pattern_start_[Sz(k)]; p < pattern_start_[Sz(k) + 1]; ++p) {
          const Index r = pattern_row_[Sz(p)];
          const Index step = step_of_row_[Sz(r)];
          if (step >= sb && step < se && mpz_sgn(Z(w_, step)) != 0) mpz_addmul(t, original_[Sz(p)].get(), Z(w_, step));
        }
        any = any || mpz_sgn(t) != 0;
      }
      if (!any) continue;
      mpz_srcptr det_j = det_of(j);
      for (Index e = border_begin; e < m; ++e) {  // H/den − t/det_j = (H·det_j − t·den)/(den·det_j)
        mpz_ptr h = Z(g_, e);
        mpz_mul(h, h, det_j);
        mpz_submul(h, Z(u_, e), den);
      }
      mpz_mul(den, den, det_j);
    }
    SolveChainTransposed(blocks, g_);
    mpz_set(det_s, piv_[Sz(m - 1)].get());
    ReduceBorder(g_, det_s);  // ŷ = ζ/det_S in lowest common terms, as in Solve
  }
  // y by row: each block over its own denominator y_den_[j].
  for (Index j = 0; j < blocks; ++j) {
    const Index sb = chain_step_begin_[Sz(j)], se = chain_step_end_[Sz(j)];
    const Index rb = chain_row_begin_[Sz(j)], re = chain_row_end_[Sz(j)];
    mpz_srcptr det_j = det_of(j);
    bool schur_nonzero = false;
    for (Index q = rb + (se - sb); q < re; ++q)
      if (mpz_sgn(Z(g_, step_of_row_[Sz(rows_[Sz(q)])])) != 0) schur_nonzero = true;
    mpz_ptr yd = Z(y_den_, j);
    if (!schur_nonzero) {
      // y_Pj = ω_j/det_j, y_Rj = 0.
      if (det_j && y_block_nonzero_[Sz(j)]) {
        mpz_set(yd, det_j);
      } else {
        mpz_set_ui(yd, 1);
      }
      for (Index s = sb; s < se; ++s) {
        if (y_block_nonzero_[Sz(j)]) {
          mpz_set(Z(y_, prow_[Sz(s)]), Z(w_, s));
        } else {
          mpz_set_ui(Z(y_, prow_[Sz(s)]), 0);
        }
      }
      for (Index q = rb + (se - sb); q < re; ++q) mpz_set_ui(Z(y_, rows_[Sz(q)]), 0);
    } else {
      // y_Pj = D_j⁻ᵀ(C_j − F_jᵀ y_Rj): with y_Rj = det_j·ζ/(det_S·den), the integer right-hand side
      // w_s = det_S·den·C_s − Σ_{r∈R_j} M_rs·det_j·ζ_r and y_Pj = det_j D_j⁻ᵀ w/(det_j·det_S·den).
      mpz_ptr scaled = scaled_.get();
      mpz_mul(scaled, det_s, den);
      for (Index s = sb; s < se; ++s) {
        mpz_ptr ws = Z(w_, s);
        mpz_mul(ws, scaled, Z(c_, s));
        const Index k = ecol_[Sz(s)];
        for (Index p = pattern_start_[Sz(k)]; p < pattern_start_[Sz(k) + 1]; ++p) {
          const Index step = step_of_row_[Sz(pattern_row_[Sz(p)])];
          if (step < border_begin || mpz_sgn(Z(g_, step)) == 0) continue;
          mpz_mul(t_.get(), original_[Sz(p)].get(), Z(g_, step));
          if (det_j) mpz_mul(t_.get(), t_.get(), det_j);
          mpz_sub(ws, ws, t_.get());
        }
      }
      SolveChainTransposed(j, w_);
      mpz_set(yd, scaled);
      if (det_j) mpz_mul(yd, yd, det_j);
      for (Index s = sb; s < se; ++s) mpz_set(Z(y_, prow_[Sz(s)]), Z(w_, s));
      for (Index q = rb + (se - sb); q < re; ++q) {
        const Index r = rows_[Sz(q)];
        mpz_ptr y = Z(y_, r);
        mpz_set(y, Z(g_, step_of_row_[Sz(r)]));
        if (det_j) {
          mpz_mul(y, y, det_j);
          mpz_mul(y, y, det_j);
        }
      }
    }
    mpz_mul(yd, yd, delta);
    if (mpz_sgn(yd) < 0) {
      mpz_neg(yd, yd);
      for (Index q = rb; q < re; ++q) mpz_neg(Z(y_, rows_[Sz(q)]), Z(y_, rows_[Sz(q)]));
    }
  }
  mpq_ptr out = out_.get();
  for (Index i = 0; i < m; ++i) {
    mpz_srcptr y = Z(y_, i);
    if (mpz_sgn(y) == 0) {
      v[i] = Q(0);
      approx_y_[Sz(i)] = 0.0;
      continue;
    }
    mpz_set(mpq_numref(out), y);
    mpz_set(mpq_denref(out), Z(y_den_, block_of_row_[Sz(i)]));
    mpq_canonicalize(out);
    v[i] = Q(out);
    approx_y_[Sz(i)] = mpq_get_d(out);
  }
}

void FractionFreeLu::SetColumns(const std::vector<Index>& col_start, const std::vector<Index>& row_index,
                                const std::vector<Q>& value) {
  column_start_ = col_start;
  column_row_ = row_index;
  const std::size_t n = col_start.empty() ? 0 : col_start.size() - 1;
  column_value_.assign(value.size(), Integer());
  column_scale_.assign(n, Integer());
  for (std::size_t j = 0; j < n; ++j) {
    mpz_ptr s = column_scale_[j].get();
    mpz_set_ui(s, 1);
    const auto first = Sz(col_start[j]), last = Sz(col_start[j + 1]);
    for (std::size_t p = first; p < last; ++p) mpz_lcm(s, s, mpq_denref(value[p].mpq()));
    for (std::size_t p = first; p < last; ++p) {
      mpz_divexact(column_value_[p].get(), s, mpq_denref(value[p].mpq()));
      mpz_mul(column_value_[p].get(), column_value_[p].get(), mpq_numref(value[p].mpq()));
    }
  }
  approx_value_.resize(value.size());
  for (std::size_t p = 0; p < value.size(); ++p) approx_value_[p] = mpq_get_d(value[p].mpq());
}

int FractionFreeLu::EstimatedReducedCostSign(const Q& c, Index j) const {
  // LPX-001's filter: with the double images of c, A_j and y (relative error ≤ 2⁻⁵² each, in the
  // normal range), |d̃ − d| ≤ (k + 4)·2⁻⁵²·M, M = |c̃| + Σ|ã_i ỹ_i|, k the column's nonzeros.
  const double cd = mpq_get_d(c.mpq());
  if (cd == 0.0 && mpq_sgn(c.mpq()) != 0) return 2;
  double d = cd, magnitude = std::abs(cd);
  const auto first = Sz(column_start_[Sz(j)]), last = Sz(column_start_[Sz(j) + 1]);
  for (std::size_t p = first; p < last; ++p) {
    const double y = approx_y_[Sz(column_row_[p])];
    if (y == 0.0) {
      if (mpz_sgn(y_[Sz(column_row_[p])].get()) != 0) return 2;  // y_i underflowed
      continue;
    }
    const double a = approx_value_[p];
    if (!(std::abs(a) > 1e-200 && std::abs(y) > 1e-200 && std::abs(y) < 1e200)) return 2;
    const double t = a * y;
    d -= t;
    magnitude += std::abs(t);
  }
  const double bound = static_cast<double>(last - first + 4) * 4.5e-16 * magnitude + 1e-290;
  if (std::abs(d) > bound) return d > 0 ? 1 : -1;
  return 2;  // inconclusive
}

void FractionFreeLu::ColumnTimesY(Index j) {
  // A_jᵀy = Σ_b (Σ_{p in block b} column_value_p·y_row(p))/y_den_b, combined as t_/den_.
  Index touched = 0;
  const auto first = Sz(column_start_[Sz(j)]), last = Sz(column_start_[Sz(j) + 1]);
  for (std::size_t p = first; p < last; ++p) {
    const Index r = column_row_[p];
    mpz_srcptr y = Z(y_, r);
    if (mpz_sgn(y) == 0) continue;
    const Index b = block_of_row_[Sz(r)];
    if (!mark_[Sz(b)]) {
      mark_[Sz(b)] = 1;
      mpz_set_ui(Z(sums_, b), 0);
      touched_[Sz(touched++)] = b;
    }
    mpz_addmul(Z(sums_, b), column_value_[p].get(), y);
  }
  mpz_set_ui(t_.get(), 0);
  mpz_set_ui(den_.get(), 1);
  for (Index k = 0; k < touched; ++k) {
    const Index b = touched_[Sz(k)];
    mark_[Sz(b)] = 0;
    if (k == 0) {
      mpz_set(t_.get(), Z(sums_, b));
      mpz_set(den_.get(), Z(y_den_, b));
      continue;
    }
    mpz_mul(t_.get(), t_.get(), Z(y_den_, b));
    mpz_addmul(t_.get(), Z(sums_, b), den_.get());
    mpz_mul(den_.get(), den_.get(), Z(y_den_, b));
  }
}

int FractionFreeLu::ReducedCostSign(const Q& c, Index j) {
  if (const int estimate = EstimatedReducedCostSign(c, j); estimate != 2) return estimate;
  ColumnTimesY(j);
  if (mpz_sgn(t_.get()) == 0) return mpq_sgn(c.mpq());
  // sign((c_num·s_j·D − c_den·t)/(c_den·s_j·D)) with c_den, s_j, D > 0: the numerator's sign.
  mpq_ptr out = out_.get();
  mpz_mul(scaled_.get(), column_scale_[Sz(j)].get(), den_.get());
  mpz_mul(mpq_numref(out), mpq_numref(c.mpq()), scaled_.get());
  mpz_submul(mpq_numref(out), mpq_denref(c.mpq()), t_.get());
  return mpz_sgn(mpq_numref(out));
}

FractionFreeLu::Q FractionFreeLu::ReducedCost(const Q& c, Index j) {
  // A_jᵀy = t/(s_j·D): c − that = (c_num·s_j·D − c_den·t)/(c_den·s_j·D).
  ColumnTimesY(j);
  if (mpz_sgn(t_.get()) == 0) return c;
  mpq_ptr out = out_.get();
  mpz_mul(scaled_.get(), column_scale_[Sz(j)].get(), den_.get());
  mpz_mul(mpq_numref(out), mpq_numref(c.mpq()), scaled_.get());
  mpz_submul(mpq_numref(out), mpq_denref(c.mpq()), t_.get());
  mpz_mul(mpq_denref(out), mpq_denref(c.mpq()), scaled_.get());
  mpq_canonicalize(out);
  return Q(out);
}

}  // namespace internal
}  // namespace polystance
