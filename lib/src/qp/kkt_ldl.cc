#include "kkt_ldl.h"

#include <algorithm>
#include <stdexcept>

extern "C" {
#include <amd.h>
#include <ldl.h>
}

namespace polystance::internal {

void KktLdl::Analyze(const QpSparseMatrix& pu, const QpSparseMatrix& a) {
  n_ = static_cast<int>(pu.cols());
  m_ = static_cast<int>(a.rows());
  size_ = n_ + m_;
  const int N = size_;
  // Entries of the upper triangle in the original ordering: (row, col); sources are recorded by
  // position in this list: first the off-diagonal P entries, then A, then the N diagonals.
  std::vector<int> rows, cols;
  p_map_.assign(pu.nonZeros(), -1);
  std::vector<int> p_entry(pu.nonZeros(), -1);
  for (int j = 0; j < n_; ++j)
    for (int k = pu.outerIndexPtr()[j]; k < pu.outerIndexPtr()[j + 1]; ++k) {
      const int i = pu.innerIndexPtr()[k];
      if (i < j) {
        p_entry[k] = static_cast<int>(rows.size());
        rows.push_back(i);
        cols.push_back(j);
      }
    }
  std::vector<int> a_entry(a.nonZeros());
  for (int j = 0; j < n_; ++j)
    for (int k = a.outerIndexPtr()[j]; k < a.outerIndexPtr()[j + 1]; ++k) {
      a_entry[k] = static_cast<int>(rows.size());
      rows.push_back(j);
      cols.push_back(n_ + a.innerIndexPtr()[k]);
    }
  const int first_diag = static_cast<int>(rows.size());
  for (int k = 0; k < N; ++k) {
    rows.push_back(k);
    cols.push_back(k);
  }
  const int nnz = static_cast<int>(rows.size());
  // CSC of the upper triangle for AMD (which symmetrizes the pattern itself).
  std::vector<int> kp(N + 1, 0), ki(nnz);
  for (int e = 0; e < nnz; ++e) ++kp[cols[e] + 1];
  for (int j = 0; j < N; ++j) kp[j + 1] += kp[j];
  {
    std::vector<int> next(kp.begin(), kp.end() - 1);
    for (int e = 0; e < nnz; ++e) ki[next[cols[e]]++] = rows[e];
  }
  perm_.assign(N, 0);
  pinv_.assign(N, 0);
  if (N > 0) {
    double control[AMD_CONTROL], info[AMD_INFO];
    amd_defaults(control);
    const int status = amd_order(N, kp.data(), ki.data(), perm_.data(), control, info);
    if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED) throw std::runtime_error("AMD ordering failed");
  }
  for (int k = 0; k < N; ++k) pinv_[perm_[k]] = k;
  sign_.assign(N, 1);
  for (int k = 0; k < N; ++k) sign_[k] = perm_[k] < n_ ? 1 : -1;
  // Permuted upper triangle C = (Π K Πᵀ)upper and the position of each source entry in it.
  std::vector<int> prow(nnz), pcol(nnz);
  cp_.assign(N + 1, 0);
  for (int e = 0; e < nnz; ++e) {
    const int i = pinv_[rows[e]], j = pinv_[cols[e]];
    prow[e] = std::min(i, j);
    pcol[e] = std::max(i, j);
    ++cp_[pcol[e] + 1];
  }
  for (int j = 0; j < N; ++j) cp_[j + 1] += cp_[j];
  ci_.assign(nnz, 0);
  cx_.assign(nnz, 0.0);
  std::vector<int> position(nnz);
  {
    std::vector<int> next(cp_.begin(), cp_.end() - 1);
    for (int e = 0; e < nnz; ++e) {
      position[e] = next[pcol[e]]++;
      ci_[position[e]] = prow[e];
    }
  }
  for (size_t k = 0; k < p_entry.size(); ++k) p_map_[k] = p_entry[k] >= 0 ? position[p_entry[k]] : -1;
  a_map_.assign(a.nonZeros(), 0);
  for (size_t k = 0; k < a_entry.size(); ++k) a_map_[k] = position[a_entry[k]];
  diag_map_.assign(N, 0);
  for (int k = 0; k < N; ++k) diag_map_[k] = position[first_diag + k];
  p_diag_.assign(n_, 0.0);
  // Symbolic factorization of C (already permuted: no permutation passed to LDL).
  lp_.assign(N + 1, 0);
  parent_.assign(N, 0);
  lnz_.assign(N, 0);
  flag_.assign(N, 0);
  if (N > 0) ldl_symbolic(N, cp_.data(), ci_.data(), lp_.data(), parent_.data(), lnz_.data(), flag_.data(), nullptr, nullptr);
  li_.assign(std::max(lp_[N], 1), 0);
  lx_.assign(std::max(lp_[N], 1), 0.0);
  d_.assign(N, 0.0);
  y_.assign(N, 0.0);
  pattern_.assign(N, 0);
  work_.assign(N, 0.0);
}

void KktLdl::SetMatrices(const QpSparseMatrix& pu, const QpSparseMatrix& a) {
  std::fill(p_diag_.begin(), p_diag_.end(), 0.0);
  for (int j = 0; j < n_; ++j)
    for (int k = pu.outerIndexPtr()[j]; k < pu.outerIndexPtr()[j + 1]; ++k) {
      if (p_map_[k] >= 0) cx_[p_map_[k]] = pu.valuePtr()[k];
      else p_diag_[j] += pu.valuePtr()[k];
    }
  for (long k = 0; k < a.nonZeros(); ++k) cx_[a_map_[k]] = a.valuePtr()[k];
}

void KktLdl::SetDiagonal(const double* hx, const double* hy) {
  for (int j = 0; j < n_; ++j) cx_[diag_map_[j]] = p_diag_[j] + hx[j];
  for (int i = 0; i < m_; ++i) cx_[diag_map_[n_ + i]] = -hy[i];
}

// Up-looking LDLᵀ (the algorithm of SuiteSparse ldl_numeric) with a signed pivot floor.
int KktLdl::Factor(double delta, int* wrong_inertia) {
  const int N = size_;
  int replaced = 0;
  *wrong_inertia = 0;
  for (int k = 0; k < N; ++k) {
    y_[k] = 0.0;
    int top = N;
    flag_[k] = k;
    lnz_[k] = 0;
    for (int p = cp_[k]; p < cp_[k + 1]; ++p) {
      int i = ci_[p];
      if (i > k) continue;
      y_[i] += cx_[p];
      int len = 0;
      for (; flag_[i] != k; i = parent_[i]) {
        pattern_[len++] = i;
        flag_[i] = k;
      }
      while (len > 0) pattern_[--top] = pattern_[--len];
    }
    double dk = y_[k];
    y_[k] = 0.0;
    for (; top < N; ++top) {
      const int i = pattern_[top];
      const double yi = y_[i];
      y_[i] = 0.0;
      const int p2 = lp_[i] + lnz_[i];
      int p;
      for (p = lp_[i]; p < p2; ++p) y_[li_[p]] -= lx_[p] * yi;
      const double l_ki = yi / d_[i];
      dk -= l_ki * yi;
      li_[p] = k;
      lx_[p] = l_ki;
      ++lnz_[i];
    }
    const double s = sign_[k];
    if (!(s * dk > delta)) {
      if (!(s * dk > 0.0)) ++*wrong_inertia;
      dk = s * delta;
      ++replaced;
    }
    d_[k] = dk;
  }
  return replaced;
}

void KktLdl::Solve(double* b) {
  const int N = size_;
  for (int k = 0; k < N; ++k) work_[k] = b[perm_[k]];
  ldl_lsolve(N, work_.data(), lp_.data(), li_.data(), lx_.data());
  ldl_dsolve(N, work_.data(), d_.data());
  ldl_ltsolve(N, work_.data(), lp_.data(), li_.data(), lx_.data());
  for (int k = 0; k < N; ++k) b[perm_[k]] = work_[k];
}

}  // namespace polystance::internal
