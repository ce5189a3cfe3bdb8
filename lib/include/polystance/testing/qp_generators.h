#pragma once
/// \file Known-solution QP generators shared by tests, property tests, fuzzers and benchmarks
/// (spec/qp.md QP-010): pick x*, an active set and strictly positive multipliers, then derive q
/// and the bounds so that (x*, y*, w*) satisfies the KKT conditions with strict complementarity.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "polystance/qp/qp_problem.h"

namespace polystance::testing {

/// Which side of a row or bound is active at x*: none, the lower, the upper, or an equality.
enum class QpActiveSide { kInactive, kLower, kUpper, kEquality };

struct KnownSolutionQp {
  QpProblem problem;
  Eigen::VectorXd x, y, w;                 ///< the solution and its multipliers (QP-002 signs)
  std::vector<QpActiveSide> row_sides;     ///< m
  std::vector<QpActiveSide> bound_sides;   ///< n
};

struct KnownSolutionOptions {
  int num_variables = 10;
  int num_inequalities = 8;   ///< rows with l < u
  int num_equalities = 2;     ///< rows with l = u
  double density = 0.5;       ///< probability of a nonzero in A and in the factor of P
  double active_fraction = 0.4;  ///< share of inequality rows and of bounds that are active
  int psd_rank_deficit = 0;   ///< P = MᵀM with M of n − deficit rows (0: P = MᵀM + I, PD)
  double infinite_fraction = 0.3;  ///< share of inactive sides left infinite
};

/// Deterministic for a given seed. The active rows, equalities and active bounds together are
/// at most n/2, and their gradients are generically independent, so y*, w* are unique.
inline KnownSolutionQp MakeKnownSolutionQp(const KnownSolutionOptions& o, std::uint32_t seed) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), positive(0.5, 2.0), gap(0.2, 2.0), coin(0.0, 1.0);
  const int n = o.num_variables;
  const int mi = o.num_inequalities;
  const int me = o.num_equalities;
  const int m = mi + me;
  KnownSolutionQp k;
  QpProblem& p = k.problem;
  p.name = "known_solution_" + std::to_string(seed);
  // P = MᵀM (+ I when positive definite is asked for).
  const int rank = std::max(0, n - o.psd_rank_deficit);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rank, n);
  for (int i = 0; i < rank; ++i)
    for (int j = 0; j < n; ++j)
      if (coin(rng) < o.density || i == j) M(i, j) = unit(rng);
  Eigen::MatrixXd P = M.transpose() * M;
  if (o.psd_rank_deficit == 0) P += Eigen::MatrixXd::Identity(n, n);
  std::vector<Eigen::Triplet<double>> pt;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i)
      if (P(i, j) != 0.0) pt.emplace_back(i, j, P(i, j));
  p.P.resize(n, n);
  p.P.setFromTriplets(pt.begin(), pt.end());
  p.P.makeCompressed();
  // A: random sparse rows, each with at least one nonzero.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j)
      if (coin(rng) < o.density) A(i, j) = unit(rng);
    A(i, static_cast<int>(rng() % n)) += 1.0;
  }
  std::vector<Eigen::Triplet<double>> at;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (A(i, j) != 0.0) at.emplace_back(i, j, A(i, j));
  p.A.resize(m, n);
  p.A.setFromTriplets(at.begin(), at.end());
  p.A.makeCompressed();
  k.x = Eigen::VectorXd(n);
  for (int j = 0; j < n; ++j) k.x[j] = 2.0 * unit(rng);
  const Eigen::VectorXd ax = A * k.x;
  k.y = Eigen::VectorXd::Zero(m);
  k.w = Eigen::VectorXd::Zero(n);
  p.l.resize(m);
  p.u.resize(m);
  p.lb.resize(n);
  p.ub.resize(n);
  k.row_sides.assign(m, QpActiveSide::kInactive);
  k.bound_sides.assign(n, QpActiveSide::kInactive);
  int budget = n / 2 - me;  // active inequality rows + active bounds
  auto inactive_side = [&](double at_value, double sign) {
    return coin(rng) < o.infinite_fraction ? sign * kInf : at_value + sign * gap(rng);
  };
  for (int i = 0; i < m; ++i) {
    if (i >= mi) {
      k.row_sides[i] = QpActiveSide::kEquality;
      p.l[i] = p.u[i] = ax[i];
      // Sign first, then size: the operands of * are unsequenced, the draws must not be.
      const double sign = coin(rng) < 0.5 ? -1.0 : 1.0;
      k.y[i] = sign * positive(rng);
      continue;
    }
    const bool active = budget > 0 && coin(rng) < o.active_fraction;
    if (active) {
      --budget;
      if (coin(rng) < 0.5) {
        k.row_sides[i] = QpActiveSide::kUpper;
        p.u[i] = ax[i];
        p.l[i] = inactive_side(ax[i], -1.0);
        k.y[i] = positive(rng);
      } else {
        k.row_sides[i] = QpActiveSide::kLower;
        p.l[i] = ax[i];
        p.u[i] = inactive_side(ax[i], 1.0);
        k.y[i] = -positive(rng);
      }
    } else {
      p.l[i] = inactive_side(ax[i], -1.0);
      p.u[i] = coin(rng) < 0.5 || std::isfinite(p.l[i]) ? inactive_side(ax[i], 1.0) : ax[i] + gap(rng);
    }
  }
  for (int j = 0; j < n; ++j) {
    const bool active = budget > 0 && coin(rng) < o.active_fraction;
    if (active) {
      --budget;
      if (coin(rng) < 0.5) {
        k.bound_sides[j] = QpActiveSide::kUpper;
        p.ub[j] = k.x[j];
        p.lb[j] = inactive_side(k.x[j], -1.0);
        k.w[j] = positive(rng);
      } else {
        k.bound_sides[j] = QpActiveSide::kLower;
        p.lb[j] = k.x[j];
        p.ub[j] = inactive_side(k.x[j], 1.0);
        k.w[j] = -positive(rng);
      }
    } else {
      p.lb[j] = inactive_side(k.x[j], -1.0);
      p.ub[j] = inactive_side(k.x[j], 1.0);
    }
  }
  // Stationarity fixes q: Px* + q + Aᵀy* + w* = 0.
  p.q = -(P * k.x + A.transpose() * k.y + k.w);
  p.r = 0.0;
  return k;
}

/// An infeasible variant of `problem`: one extra row a_rowᵀx ≥ u_row + margin (the copy of row
/// `row`, which must have a finite upper bound and at least one entry) contradicting it by
/// `margin` > 0. Used for infeasible MPC instances in tests and benchmarks.
inline QpProblem WithContradictingRow(const QpProblem& problem, int row, double margin) {
  QpProblem p = problem;
  const int m = p.num_constraints();
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < p.A.outerSize(); ++j)
    for (QpSparseMatrix::InnerIterator it(p.A, j); it; ++it) {
      t.emplace_back(it.row(), it.col(), it.value());
      if (it.row() == row) t.emplace_back(m, it.col(), it.value());
    }
  p.A.resize(m + 1, p.num_variables());
  p.A.setFromTriplets(t.begin(), t.end());
  p.A.makeCompressed();
  p.l.conservativeResize(m + 1);
  p.u.conservativeResize(m + 1);
  p.l[m] = problem.u[row] + margin;
  p.u[m] = std::numeric_limits<double>::infinity();
  p.row_names.clear();
  return p;
}

/// First row with at least one entry and a finite upper bound, or -1.
inline int FirstContradictableRow(const QpProblem& problem) {
  const QpSparseMatrix at = problem.A.transpose();
  for (int i = 0; i < problem.num_constraints(); ++i)
    if (at.col(i).nonZeros() > 0 && std::isfinite(problem.u[i])) return i;
  return -1;
}

}  // namespace polystance::testing
