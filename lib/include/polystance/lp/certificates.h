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
  double primal_residual = 0.0;     ///< ‖Ax − b‖∞ / (1 + ‖b‖∞ + ‖A‖∞‖x‖∞)
  double bound_violation = 0.0;     ///< max_j max(l_j − x_j, x_j − u_j, 0) / (1 + ‖x‖∞)
  double dual_infeasibility = 0.0;  ///< max_j sign violation of d = c − Aᵀy / (1 + ‖c‖∞)
  double duality_gap = 0.0;         ///< |cᵀx − g(y)| / (1 + |cᵀx|), g the bounded dual function
  bool ok(double tol) const {
    return primal_residual <= tol && bound_violation <= tol && dual_infeasibility <= tol && duality_gap <= tol;
  }
};

/// Result of CheckFarkasCertificate (LP-008).
struct LpFarkasCheck {
  double gap = -std::numeric_limits<double>::infinity();  ///< yᵀb − h(Aᵀy); +gap proves infeasibility
  double relative_gap = -std::numeric_limits<double>::infinity();  ///< gap / (‖y‖∞ (1 + ‖b‖∞))
  bool valid(double tol) const { return std::isfinite(gap) && relative_gap > tol; }
};

/// Result of CheckUnboundedRay (LP-009).
struct LpRayCheck {
  double residual = std::numeric_limits<double>::infinity();  ///< ‖Ad‖∞ / (‖A‖∞ ‖d‖∞)
  double cone_violation = std::numeric_limits<double>::infinity();  ///< max(−d_j: l_j finite; d_j: u_j finite) / ‖d‖∞
  double slope = 0.0;  ///< cᵀd / (‖c‖∞ ‖d‖∞); negative for a descent ray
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

/// h(z) = Σ_j sup_{l_j ≤ x_j ≤ u_j} z_j x_j (LP-008); +∞ when some z_j ≠ 0 points to an infinite
/// bound, except that |z_j| ≤ zero_tol · z_scale counts as 0 there (rounding of a zero).
template <class Scalar>
double BoundSupport(const LpProblem<Scalar>& problem, const Eigen::VectorXd& z, double zero_tol, double z_scale) {
  using T = LpScalarTraits<Scalar>;
  double h = 0.0;
  for (Eigen::Index j = 0; j < problem.cols(); ++j) {
    const double zj = z[j];
    const double l = T::ToDouble(problem.lower[j]), u = T::ToDouble(problem.upper[j]);
    const bool tiny = std::abs(zj) <= zero_tol * z_scale;
    if (zj > 0.0) {
      if (std::isfinite(u)) h += zj * u;
      else if (!tiny) return std::numeric_limits<double>::infinity();
    } else if (zj < 0.0) {
      if (std::isfinite(l)) h += zj * l;
      else if (!tiny) return std::numeric_limits<double>::infinity();
    }
  }
  return h;
}

/// Checks y as an infeasibility certificate of {Ax = b, l ≤ x ≤ u}: for every x in the bounds
/// yᵀAx ≤ h(Aᵀy), so yᵀb > h(Aᵀy) means no x satisfies Ax = b (LP-008).
template <class Scalar>
LpFarkasCheck CheckFarkasCertificate(const LpProblem<Scalar>& problem,
                                     const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& y, double zero_tol = 1e-9) {
  using T = LpScalarTraits<Scalar>;
  LpFarkasCheck out;
  if (y.size() != problem.rows()) return out;
  Eigen::VectorXd yd(y.size());
  for (Eigen::Index i = 0; i < y.size(); ++i) yd[i] = T::ToDouble(y[i]);
  const double ynorm = yd.cwiseAbs().maxCoeff();
  if (!(ynorm > 0.0) || !std::isfinite(ynorm)) return out;
  Eigen::MatrixXd a(problem.rows(), problem.cols());
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) a(i, j) = T::ToDouble(problem.A(i, j));
  Eigen::VectorXd b(problem.rows());
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = T::ToDouble(problem.b[i]);
  const Eigen::VectorXd z = a.transpose() * yd;
  const double anorm = a.size() ? a.cwiseAbs().maxCoeff() : 0.0;
  const double h = BoundSupport(problem, z, zero_tol, std::max(1.0, anorm) * ynorm);
  out.gap = yd.dot(b) - h;
  out.relative_gap = out.gap / (ynorm * (1.0 + (b.size() ? b.cwiseAbs().maxCoeff() : 0.0)));
  return out;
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
  double cone = 0.0, slope = 0.0;
  for (Eigen::Index j = 0; j < problem.cols(); ++j) {
    const double dj = T::ToDouble(d[j]);
    if (T::IsFinite(problem.lower[j])) cone = std::max(cone, -dj);
    if (T::IsFinite(problem.upper[j])) cone = std::max(cone, dj);
    slope += T::ToDouble(problem.c[j]) * dj;
  }
  out.cone_violation = cone / dnorm;
  out.slope = slope / (std::max(1.0, internal::InfNorm(problem.c)) * dnorm);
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
    out.primal_residual = out.bound_violation = out.dual_infeasibility = out.duality_gap = inf;
    return out;
  }
  const double xnorm = internal::InfNorm(x), bnorm = internal::InfNorm(problem.b);
  const double cnorm = internal::InfNorm(problem.c), anorm = internal::InfNorm(problem.A);
  double res = 0.0;
  for (Eigen::Index i = 0; i < problem.rows(); ++i) {
    double s = -T::ToDouble(problem.b[i]);
    for (Eigen::Index j = 0; j < problem.cols(); ++j) s += T::ToDouble(problem.A(i, j)) * T::ToDouble(x[j]);
    res = std::max(res, std::abs(s));
  }
  out.primal_residual = res / (1.0 + bnorm + anorm * xnorm);
  double bound = 0.0, dual_inf = 0.0, cx = 0.0, g = 0.0;
  for (Eigen::Index i = 0; i < problem.rows(); ++i) g += T::ToDouble(problem.b[i]) * T::ToDouble(y[i]);
  for (Eigen::Index j = 0; j < problem.cols(); ++j) {
    const double xj = T::ToDouble(x[j]);
    const double l = T::ToDouble(problem.lower[j]), u = T::ToDouble(problem.upper[j]);
    bound = std::max({bound, l - xj, xj - u});
    double dj = T::ToDouble(problem.c[j]);
    for (Eigen::Index i = 0; i < problem.rows(); ++i) dj -= T::ToDouble(problem.A(i, j)) * T::ToDouble(y[i]);
    cx += T::ToDouble(problem.c[j]) * xj;
    // inf over [l, u] of d_j x_j: at l when d_j > 0, at u when d_j < 0.
    if (dj > 0.0) {
      if (std::isfinite(l)) g += dj * l;
      else dual_inf = std::max(dual_inf, dj);
    } else if (dj < 0.0) {
      if (std::isfinite(u)) g += dj * u;
      else dual_inf = std::max(dual_inf, -dj);
    }
  }
  out.bound_violation = std::max(0.0, bound) / (1.0 + xnorm);
  out.dual_infeasibility = dual_inf / (1.0 + cnorm);
  out.duality_gap = std::abs(cx - g) / (1.0 + std::abs(cx));
  return out;
}

}  // namespace polystance
