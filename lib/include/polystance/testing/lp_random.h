#pragma once
/// \file Random small LPs and a brute-force reference solver by vertex enumeration, shared by
/// tests/lp, property tests and fuzz/lp_fuzzer.cc (LP-014).

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "polystance/lp/lp_problem.h"
#include "polystance/lp/simplex.h"

namespace polystance::testing {

/// {Ax = b, l ≤ x ≤ u} with objective c, written out member by member.
inline LpProblem<double> MakeLp(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                                const Eigen::VectorXd& l, const Eigen::VectorXd& u) {
  LpProblem<double> p;
  p.A = a;
  p.b = b;
  p.c = c;
  p.lower = l;
  p.upper = u;
  return p;
}

/// One cold floating solve of p.
inline Simplex<double>::Summary SolveCold(const LpProblem<double>& p, const Simplex<double>::Options& options = {}) {
  Simplex<double> solver(options);
  solver.Load(p);
  Simplex<double>::Summary s;
  solver.Solve(&s);
  return s;
}

/// A random LP with m equality rows and n columns: Gaussian A (full row rank almost surely),
/// b = A x0 for a point x0 inside [l, u] when `feasible`, bounds in [−3, 3] with some lower bounds
/// −1 and upper bounds +2 around x0; all bounds finite so the optimum is attained at a vertex.
inline LpProblem<double> RandomBoundedLp(std::mt19937& rng, int m, int n, bool feasible = true) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  LpProblem<double> p;
  p.A.resize(m, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) p.A(i, j) = std::round(gauss(rng) * 4.0) / 4.0;
  p.c.resize(n);
  for (int j = 0; j < n; ++j) p.c[j] = std::round(gauss(rng) * 4.0) / 4.0;
  p.lower.resize(n);
  p.upper.resize(n);
  Eigen::VectorXd x0(n);
  for (int j = 0; j < n; ++j) {
    x0[j] = std::round((unit(rng) * 4.0 - 2.0) * 8.0) / 8.0;
    p.lower[j] = x0[j] - std::round(1.0 + 2.0 * unit(rng));
    p.upper[j] = x0[j] + std::round(2.0 * unit(rng));
  }
  p.b = p.A * x0;
  if (!feasible && m > 0) {
    // Push b far outside A·[l, u]: |b_0| larger than the maximum of |row 0 · x| over the box.
    double reach = 0.0;
    for (int j = 0; j < n; ++j)
      reach += std::abs(p.A(0, j)) * std::max(std::abs(p.lower[j]), std::abs(p.upper[j]));
    p.b[0] = reach + 1.0 + unit(rng);
  }
  return p;
}

/// Result of the brute-force reference: nullopt objective when no basic solution is feasible.
struct BruteForceResult {
  std::optional<double> objective;
  Eigen::VectorXd x;
};

/// Enumerates every basis (m columns with an invertible submatrix) and every assignment of the
/// nonbasic variables to their bounds; requires finite bounds, full-row-rank A, n ≤ 12.
inline BruteForceResult BruteForceLp(const LpProblem<double>& p, double tol = 1e-9) {
  const int m = static_cast<int>(p.rows()), n = static_cast<int>(p.cols());
  BruteForceResult best;
  std::vector<int> pick(n, 0);
  std::fill(pick.end() - m, pick.end(), 1);
  do {
    std::vector<int> basic, nonbasic;
    for (int j = 0; j < n; ++j) (pick[j] ? basic : nonbasic).push_back(j);
    Eigen::MatrixXd B(m, m);
    for (int k = 0; k < m; ++k) B.col(k) = p.A.col(basic[k]);
    Eigen::FullPivLU<Eigen::MatrixXd> lu;  // an empty matrix may not be factorized
    if (m > 0) {
      lu.compute(B);
      if (lu.rank() < m) continue;
    }
    const int free_count = static_cast<int>(nonbasic.size());
    for (long mask = 0; mask < (1L << free_count); ++mask) {
      Eigen::VectorXd x(n);
      for (int k = 0; k < free_count; ++k) {
        const int j = nonbasic[k];
        x[j] = (mask >> k) & 1 ? p.upper[j] : p.lower[j];
      }
      Eigen::VectorXd rhs = p.b;
      for (int k = 0; k < free_count; ++k) rhs -= p.A.col(nonbasic[k]) * x[nonbasic[k]];
      if (m > 0) {
        const Eigen::VectorXd xb = lu.solve(rhs);
        for (int k = 0; k < m; ++k) x[basic[k]] = xb[k];
      } else if (rhs.size() && rhs.cwiseAbs().maxCoeff() > tol) {
        continue;
      }
      bool ok = true;
      for (int j = 0; j < n && ok; ++j)
        ok = x[j] >= p.lower[j] - tol * (1 + std::abs(p.lower[j])) && x[j] <= p.upper[j] + tol * (1 + std::abs(p.upper[j]));
      if (!ok) continue;
      const double obj = p.c.dot(x);
      if (!best.objective || obj < *best.objective) {
        best.objective = obj;
        best.x = x;
      }
    }
  } while (std::next_permutation(pick.begin(), pick.end()));
  return best;
}

}  // namespace polystance::testing
