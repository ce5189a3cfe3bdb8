#pragma once
/// \file Evidence checkers recomputed from the LP data alone (LP-007, LP-008, LP-009): they never
/// look at the solver's internal state, so they also check results produced elsewhere.

#include <algorithm>
#include <cmath>
#include <limits>

#include "polystance/lp/lp_problem.h"

namespace polystance {

/// Result of CheckOptimality (LP-007): every measure is relative and ≥ 0.
struct LpOptimalityCheck {
  double primal_residual = 0.0;     ///< max_i |(Ax − b)_i| / (|b_i| + Σ_j |A_ij x_j| + max_j |A_ij|)
  double bound_violation = 0.0;     ///< max_j max(l_j − x_j, x_j − u_j, 0) / (1 + ‖x‖∞)
  double dual_infeasibility = 0.0;  ///< max_j sign violation of d_j = c_j − (Aᵀy)_j / (1 + ‖c‖∞ + Σ_i |A_ij y_i|)
  double duality_gap = 0.0;         ///< |cᵀx − g(y)| / (1 + Σ_j |c_j x_j| + Σ |terms of g|), g the bounded dual function
  double objective_gap = 0.0;       ///< |cᵀx − g(y)| itself (an optimum within τ of its reduced costs may miss by τ·ranges)
  bool ok(double tol) const {
    return primal_residual <= tol && bound_violation <= tol && dual_infeasibility <= tol && duality_gap <= tol;
  }
};

/// Result of CheckFarkasCertificate (LP-008).
struct LpFarkasCheck {
  double gap = -std::numeric_limits<double>::infinity();  ///< yᵀb − h(Aᵀy); +gap proves infeasibility
  /// gap / (Σ_i |y_i b_i| + Σ_j |z_j x̂_j|), x̂_j the bound attaining the sup in h: the gap against
  /// the magnitude of the terms it was summed from, so rounding cannot make it large and it does
  /// not depend on the scale of the data.
  double relative_gap = -std::numeric_limits<double>::infinity();
  bool valid(double tol) const { return std::isfinite(gap) && relative_gap > tol; }
};

/// Result of CheckUnboundedRay (LP-009).
struct LpRayCheck {
  double residual = std::numeric_limits<double>::infinity();  ///< ‖Ad‖∞ / (‖A‖∞ ‖d‖∞)
  double cone_violation = std::numeric_limits<double>::infinity();  ///< max(−d_j: l_j finite; d_j: u_j finite) / ‖d‖∞
  double slope = 0.0;  ///< cᵀd / Σ_j |c_j d_j|; negative for a descent ray
  bool valid(double tol) const { return residual <= tol && cone_violation <= tol && slope < -tol; }
};

namespace internal {
template <class Scalar>
double InfNorm(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& v) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) r = std::max(r, std::abs(LpScalarTraits<Scalar>::ToDouble(v[i])));
  return r;
}
template <class Scalar>
double InfNorm(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& a) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    double row = 0.0;
    for (Eigen::Index j = 0; j < a.cols(); ++j) row += std::abs(LpScalarTraits<Scalar>::ToDouble(a(i, j)));
    r = std::max(r, row);
  }
  return r;
}
}  // namespace internal

/// Checks y as an infeasibility certificate of {Ax = b, l ≤ x ≤ u}: for every x in the bounds
/// yᵀAx ≤ h(Aᵀy) with h(z) = Σ_j sup_{l_j ≤ x_j ≤ u_j} z_j x_j, so yᵀb > h(Aᵀy) means no x satisfies
/// Ax = b (LP-008). h = +∞ when some z_j points to an infinite bound, except that
/// |z_j| ≤ zero_tol·max|A|·‖y‖₁ counts as 0 there (rounding of a zero). Allocation-free, so the
/// simplex can certify its own verdict.
template <class Scalar>
LpFarkasCheck CheckFarkasCertificate(const LpProblem<Scalar>& problem,
                                     const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& y, double zero_tol = 1e-9) {
  using T = LpScalarTraits<Scalar>;
  LpFarkasCheck out;
  if (y.size() != problem.rows()) return out;
  double ynorm = 0.0, y1 = 0.0, yb = 0.0, yb_magnitude = 0.0, anorm = 0.0;
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const double yi = T::ToDouble(y[i]), bi = T::ToDouble(problem.b[i]);
    ynorm = std::max(ynorm, std::abs(yi));
    y1 += std::abs(yi);
    yb += yi * bi;
    yb_magnitude += std::abs(yi * bi);
  }
  if (!(ynorm > 0.0) || !std::isfinite(y1)) return out;
  for (Eigen::Index j = 0; j < problem.cols(); ++j)
    for (Eigen::Index i = 0; i < problem.rows(); ++i) anorm = std::max(anorm, std::abs(T::ToDouble(problem.A(i, j))));
  double h = 0.0, h_magnitude = 0.0;
  for (Eigen::Index j = 0; j < problem.cols(); ++j) {
    double zj = 0.0;
    for (Eigen::Index i = 0; i < problem.rows(); ++i) zj += T::ToDouble(problem.A(i, j)) * T::ToDouble(y[i]);
    if (zj == 0.0) continue;
    const double bound = T::ToDouble(zj > 0.0 ? problem.upper[j] : problem.lower[j]);
    if (std::isfinite(bound)) {
      h += zj * bound;
      h_magnitude += std::abs(zj * bound);
    } else if (std::abs(zj) > zero_tol * anorm * y1) {
      h = std::numeric_limits<double>::infinity();
      break;
    }
  }
  out.gap = yb - h;
  const double scale = yb_magnitude + h_magnitude;
  if (std::isfinite(out.gap) && scale > 0.0) out.relative_gap = out.gap / scale;
  return out;
}

/// The Farkas gap yᵀb − h(Aᵀy) of LP-008 computed in Scalar itself, with no zero tolerance: exact
/// for an exact Scalar (then gap > 0 is a proof). Returns false when h = +∞ (some (Aᵀy)_j ≠ 0
/// points to an infinite bound) or the sizes disagree; otherwise stores the gap in *gap.
template <class Scalar>
bool FarkasGap(const LpProblem<Scalar>& problem, const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& y, Scalar* gap) {
  using T = LpScalarTraits<Scalar>;
  if (y.size() != problem.rows()) return false;
  Scalar value(0);
  for (Eigen::Index i = 0; i < y.size(); ++i) value += y[i] * problem.b[i];
  for (Eigen::Index j = 0; j < problem.cols(); ++j) {
    Scalar zj(0);
    for (Eigen::Index i = 0; i < problem.rows(); ++i)
      if (y[i] != Scalar(0) && problem.A(i, j) != Scalar(0)) zj += problem.A(i, j) * y[i];
    if (zj == Scalar(0)) continue;
    const Scalar& bound = zj > Scalar(0) ? problem.upper[j] : problem.lower[j];
    if (!T::IsFinite(bound)) return false;
    value -= zj * bound;
  }
  *gap = value;
  return true;
}

/// Checks d as an unbounded ray: Ad = 0, d in the recession cone of the bounds, cᵀd < 0 (LP-009).
/// Together with one feasible point it proves that the objective is unbounded below.
template <class Scalar>
LpRayCheck CheckUnboundedRay(const LpProblem<Scalar>& problem, const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& d) {
  using T = LpScalarTraits<Scalar>;
  LpRayCheck out;
  if (d.size() != problem.cols()) return out;
  const double dnorm = internal::InfNorm(d);
  if (!(dnorm > 0.0) || !std::isfinite(dnorm)) return out;
  double res = 0.0;
  for (Eigen::Index i = 0; i < problem.rows(); ++i) {
    double s = 0.0;
    for (Eigen::Index j = 0; j < problem.cols(); ++j) s += T::ToDouble(problem.A(i, j)) * T::ToDouble(d[j]);
    res = std::max(res, std::abs(s));
  }
  out.residual = res / (std::max(1.0, internal::InfNorm(problem.A)) * dnorm);
  double cone = 0.0, slope = 0.0, slope_magnitude = 0.0;
  for (Eigen::Index j = 0; j < problem.cols(); ++j) {
    const double dj = T::ToDouble(d[j]);
    if (T::IsFinite(problem.lower[j])) cone = std::max(cone, -dj);
    if (T::IsFinite(problem.upper[j])) cone = std::max(cone, dj);
    slope += T::ToDouble(problem.c[j]) * dj;
    slope_magnitude += std::abs(T::ToDouble(problem.c[j]) * dj);
  }
  out.cone_violation = cone / dnorm;
  // cᵀd against the terms it is summed from: negative beyond their rounding, at any scale of c.
  out.slope = slope_magnitude > 0.0 ? slope / slope_magnitude : 0.0;
  return out;
}

/// Recomputes primal feasibility, dual sign feasibility and the duality gap of (x, y) (LP-007).
/// With d = c − Aᵀy the bounded dual function is g(y) = bᵀy + Σ_j inf_{l_j ≤ x_j ≤ u_j} d_j x_j;
/// a reduced cost of the wrong sign on an infinite side enters `dual_infeasibility` and not g.
template <class Scalar>
LpOptimalityCheck CheckOptimality(const LpProblem<Scalar>& problem, const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& x,
                                  const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& y) {
  using T = LpScalarTraits<Scalar>;
  LpOptimalityCheck out;
  const double inf = std::numeric_limits<double>::infinity();
  if (x.size() != problem.cols() || y.size() != problem.rows()) {
    out.primal_residual = out.bound_violation = out.dual_infeasibility = out.duality_gap = out.objective_gap = inf;
    return out;
  }
  const double xnorm = internal::InfNorm(x), cnorm = internal::InfNorm(problem.c);
  // Row i against the magnitude of its terms plus a unit change of x (the solver equilibrates
  // rows, so its tolerances are per row): |(Ax − b)_i| / (|b_i| + Σ_j |A_ij x_j| + max_j |A_ij|).
  double res = 0.0;
  for (Eigen::Index i = 0; i < problem.rows(); ++i) {
    const double bi = T::ToDouble(problem.b[i]);
    double s = -bi, magnitude = std::abs(bi), row_max = 0.0;
    for (Eigen::Index j = 0; j < problem.cols(); ++j) {
      const double aij = T::ToDouble(problem.A(i, j)), term = aij * T::ToDouble(x[j]);
      s += term;
      magnitude += std::abs(term);
      row_max = std::max(row_max, std::abs(aij));
    }
    const double scale = magnitude + row_max;
    if (s != 0.0) res = std::max(res, scale > 0.0 ? std::abs(s) / scale : inf);
  }
  out.primal_residual = res;
  double bound = 0.0, dual_inf = 0.0, cx = 0.0, cx_magnitude = 0.0, g = 0.0, g_magnitude = 0.0;
  for (Eigen::Index i = 0; i < problem.rows(); ++i) {
    const double term = T::ToDouble(problem.b[i]) * T::ToDouble(y[i]);
    g += term;
    g_magnitude += std::abs(term);
  }
  for (Eigen::Index j = 0; j < problem.cols(); ++j) {
    const double xj = T::ToDouble(x[j]);
    const double l = T::ToDouble(problem.lower[j]), u = T::ToDouble(problem.upper[j]);
    bound = std::max({bound, l - xj, xj - u});
    double dj = T::ToDouble(problem.c[j]), aty_magnitude = 0.0;
    for (Eigen::Index i = 0; i < problem.rows(); ++i) {
      const double term = T::ToDouble(problem.A(i, j)) * T::ToDouble(y[i]);
      dj -= term;
      aty_magnitude += std::abs(term);
    }
    // A sign violation of d_j against 1 + ‖c‖∞ + Σ_i |A_ij y_i|, the terms d_j is summed from.
    const double d_scale = 1.0 + cnorm + aty_magnitude;
    cx += T::ToDouble(problem.c[j]) * xj;
    cx_magnitude += std::abs(T::ToDouble(problem.c[j]) * xj);
    // inf over [l, u] of d_j x_j: at l when d_j > 0, at u when d_j < 0.
    if (dj > 0.0) {
      if (std::isfinite(l)) g += dj * l, g_magnitude += std::abs(dj * l);
      else dual_inf = std::max(dual_inf, dj / d_scale);
    } else if (dj < 0.0) {
      if (std::isfinite(u)) g += dj * u, g_magnitude += std::abs(dj * u);
      else dual_inf = std::max(dual_inf, -dj / d_scale);
    }
  }
  out.bound_violation = std::max(0.0, bound) / (1.0 + xnorm);
  out.dual_infeasibility = dual_inf;
  // The gap against the terms g was summed from: duals of an ill-conditioned basis are large and
  // their rounding, not a wrong x, would otherwise dominate.
  out.objective_gap = std::abs(cx - g);
  out.duality_gap = out.objective_gap / (1.0 + cx_magnitude + g_magnitude);
  return out;
}

}  // namespace polystance
