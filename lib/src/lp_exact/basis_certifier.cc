// BasisCertifier (LPX-017): the exact optimality check of a floating basis; see the header.

#include "lp_exact/basis_certifier.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "lp_exact/gmpq_lp_traits.h"

namespace polystance {
namespace internal {

namespace {
using Traits = LpScalarTraits<CGAL::Gmpq>;
}  // namespace

BasisCertifier::BasisCertifier(const LpProblem<Q>& problem) : problem_(problem) {
  problem_.CheckContract();
  const Index m = problem_.rows(), n = problem_.cols();
  col_start_.assign(1, 0);
  for (Index j = 0; j < n; ++j) {
    for (Index i = 0; i < m; ++i)
      if (!CGAL::is_zero(problem_.A(i, j))) {
        row_index_.push_back(i);
        value_.push_back(problem_.A(i, j));
      }
    col_start_.push_back(static_cast<Index>(row_index_.size()));
  }
  lu_.SetColumns(col_start_, row_index_, value_);
  basic_.assign(static_cast<std::size_t>(m), 0);
  position_.assign(static_cast<std::size_t>(n + m), -1);
  status_.assign(static_cast<std::size_t>(n + m), VariableStatus::kAtLower);
  b_ = FractionFreeLu::QMatrix::Constant(m, m, Q(0));
  rhs_.resize(m);
  cost_b_.resize(m);
}

void BasisCertifier::SetObjective(const QVector& c) {
  if (c.size() != problem_.cols())
    throw std::invalid_argument("c: must have " + std::to_string(problem_.cols()) + " entries");
  problem_.c = c;
}

bool BasisCertifier::Certify(const LpBasis& basis) {
  const Index m = problem_.rows(), n = problem_.cols();
  if (static_cast<Index>(basis.structural.size()) != n || static_cast<Index>(basis.artificial.size()) != m)
    throw std::invalid_argument("basis: must have " + std::to_string(n) + " structural and " + std::to_string(m) +
                                " artificial statuses");
  Index count = 0;
  for (Index j = 0; j < n + m; ++j) {
    const VariableStatus st = j < n ? basis.structural[static_cast<std::size_t>(j)]
                                    : basis.artificial[static_cast<std::size_t>(j - n)];
    status_[static_cast<std::size_t>(j)] = st;
    position_[static_cast<std::size_t>(j)] = -1;
    if (st == VariableStatus::kBasic) {
      if (count == m) return false;
      basic_[static_cast<std::size_t>(count++)] = j;
    } else if (j < n) {
      if (st == VariableStatus::kFree) return false;
      if (st == VariableStatus::kAtLower && !Traits::IsFinite(problem_.lower[j])) return false;
      if (st == VariableStatus::kAtUpper && !Traits::IsFinite(problem_.upper[j])) return false;
    }
  }
  if (count != m) return false;
  // The simplex's sparsity order (artificials and slacks first), so the blocks are eliminated
  // as Simplex<Gmpq> would.
  auto nonzeros = [&](Index j) { return j < n ? col_start_[static_cast<std::size_t>(j) + 1] - col_start_[static_cast<std::size_t>(j)] : Index(1); };
  std::sort(basic_.begin(), basic_.end(), [&](Index a, Index b) {
    const Index ca = nonzeros(a), cb = nonzeros(b);
    return ca < cb || (ca == cb && a < b);
  });
  for (Index k = 0; k < m; ++k) {
    const Index j = basic_[static_cast<std::size_t>(k)];
    position_[static_cast<std::size_t>(j)] = k;
    if (j < n) {
      b_.col(k) = problem_.A.col(j);
    } else {
      b_.col(k).setConstant(Q(0));
      b_(j - n, k) = Q(1);
    }
  }
  if (lu_.Factorize(b_) >= 0) return false;
  // x_B = B⁻¹(b − N x_N), x_N at the bounds its status names.
  rhs_ = problem_.b;
  for (Index j = 0; j < n; ++j) {
    const VariableStatus st = status_[static_cast<std::size_t>(j)];
    if (st == VariableStatus::kBasic) continue;
    const Q& xj = st == VariableStatus::kAtUpper ? problem_.upper[j] : problem_.lower[j];
    if (CGAL::is_zero(xj)) continue;
    for (Index p = col_start_[static_cast<std::size_t>(j)]; p < col_start_[static_cast<std::size_t>(j) + 1]; ++p)
      rhs_[row_index_[static_cast<std::size_t>(p)]] -= value_[static_cast<std::size_t>(p)] * xj;
  }
  lu_.SolveKept(rhs_);
  for (Index k = 0; k < m; ++k) {
    const Index j = basic_[static_cast<std::size_t>(k)];
    if (j >= n) {
      if (lu_.SolutionSign(k, Q(0)) != 0) return false;  // an artificial off 0 (phase 2)
      continue;
    }
    if (Traits::IsFinite(problem_.lower[j]) && lu_.SolutionSign(k, problem_.lower[j]) < 0) return false;
    if (Traits::IsFinite(problem_.upper[j]) && lu_.SolutionSign(k, problem_.upper[j]) > 0) return false;
  }
  // y = B⁻ᵀc_B and the reduced costs' signs.
  for (Index k = 0; k < m; ++k) {
    const Index j = basic_[static_cast<std::size_t>(k)];
    cost_b_[k] = j < n ? problem_.c[j] : Q(0);
  }
  lu_.SolveTransposed(cost_b_);
  for (Index j = 0; j < n; ++j) {
    const VariableStatus st = status_[static_cast<std::size_t>(j)];
    if (st == VariableStatus::kBasic || problem_.lower[j] == problem_.upper[j]) continue;
    const int sign = lu_.ReducedCostSign(problem_.c[j], j);
    if ((st == VariableStatus::kAtLower && sign < 0) || (st == VariableStatus::kAtUpper && sign > 0)) return false;
  }
  return true;
}

BasisCertifier::Q BasisCertifier::Value(Index j) {
  const Index k = position_[static_cast<std::size_t>(j)];
  if (k >= 0) return lu_.SolutionValue(k);
  return status_[static_cast<std::size_t>(j)] == VariableStatus::kAtUpper ? problem_.upper[j] : problem_.lower[j];
}

}  // namespace internal
}  // namespace polystance
