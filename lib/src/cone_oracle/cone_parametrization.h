#pragma once
// The cone-valued parametrization of one contact force (spec/cone_oracle.md ECO-001), shared by
// the oracle and its derivative tests.

#include <algorithm>
#include <cmath>
#include <limits>

#include "polystance/core/types.h"

namespace polystance::internal {

// Per contact point, what the parametrization and the residual need (ECO-001).
struct PointData {
  Mat3 frame;      // (t_x, t_y, n)
  Vec3 arm;        // (r_i − o)/L
  double mu = 0.0;
  double fmin = 0.0;
  double range = std::numeric_limits<double>::infinity();  // fmax − fmin
  double force_unit = 1.0;  // F [N]: N = fmin + F s² keeps s dimensionless
};

// σ(ρ) = sin ρ/ρ and κ(ρ) = σ'(ρ)/ρ = (ρ cos ρ − sin ρ)/ρ³, both even entire functions of ρ; their
// Taylor series near 0 avoid the cancellation of the closed forms (errors below 1e−15).
inline double Sinc(double rho) {
  if (rho < 1e-4) return 1.0 - rho * rho / 6.0;
  return std::sin(rho) / rho;
}
inline double SincSlopeOverRho(double rho) {
  const double r2 = rho * rho;
  if (rho < 0.1) return -1.0 / 3.0 + r2 * (1.0 / 30.0 + r2 * (-1.0 / 840.0 + r2 / 45360.0));
  return (rho * std::cos(rho) - std::sin(rho)) / (r2 * rho);
}

// The force of parameters θ = (s, u, v) in the contact frame (ECO-001):
//   N = fmin + F s²  (fmax = ∞)   or   N = fmin + (fmax − fmin) sin² s,
//   f_local = (μ N σ(ρ) u, μ N σ(ρ) v, N),   ρ = ‖(u, v)‖,
// so nᵀf = N ∈ [fmin, fmax] and ‖f_t‖ = μ N |sin ρ| ≤ μ N. With `jacobian`, ∂f_local/∂θ too.
inline Vec3 LocalForce(const PointData& p, const double* theta, Mat3* jacobian) {
  const double s = theta[0], u = theta[1], v = theta[2];
  double normal, normal_slope;
  if (std::isfinite(p.range)) {
    const double sin_s = std::sin(s);
    normal = p.fmin + p.range * sin_s * sin_s;
    normal_slope = p.range * std::sin(2.0 * s);
  } else {
    normal = p.fmin + p.force_unit * s * s;
    normal_slope = 2.0 * p.force_unit * s;
  }
  const double rho = std::hypot(u, v);
  const double sigma = Sinc(rho);
  const double scale = p.mu * normal;
  const Vec3 local(scale * sigma * u, scale * sigma * v, normal);
  if (jacobian != nullptr) {
    const double kappa = SincSlopeOverRho(rho);
    Mat3& d = *jacobian;
    d(0, 0) = p.mu * sigma * u * normal_slope;
    d(1, 0) = p.mu * sigma * v * normal_slope;
    d(2, 0) = normal_slope;
    d(0, 1) = scale * (sigma + kappa * u * u);
    d(1, 1) = scale * kappa * u * v;
    d(0, 2) = d(1, 1);
    d(1, 2) = scale * (sigma + kappa * v * v);
    d(2, 1) = 0.0;
    d(2, 2) = 0.0;
  }
  return local;
}

// The parameters of the force with normal fmin + extra, extra ∈ [0, fmax − fmin], and tangential
// part ratio · μN along the unit 2-vector `direction`, ratio ∈ [0, 1]: the inverse of LocalForce
// with s ≥ 0 (s ∈ [0, π/2]) and ρ = asin(ratio) ∈ [0, π/2].
inline void EncodeForce(const PointData& p, double extra, double ratio, const Eigen::Vector2d& direction,
                        double* theta) {
  theta[0] = std::isfinite(p.range) ? std::asin(std::sqrt(std::clamp(extra / p.range, 0.0, 1.0)))
                                    : std::sqrt(std::max(extra, 0.0) / p.force_unit);
  const double rho = std::asin(std::clamp(ratio, 0.0, 1.0));
  theta[1] = rho * direction.x();
  theta[2] = rho * direction.y();
}

// The Euclidean projection onto the cone with bounds {‖t‖ ≤ μN, fmin ≤ N ≤ fmax} (contact frame):
// the projection onto the second-order cone if its N is within the bounds, else the nearer of the
// projections onto the disks N = fmin and N = fmax (a bound is then active at the projection).
inline Vec3 ProjectOntoCone(const PointData& p, const Vec3& x) {
  const Eigen::Vector2d t = x.head<2>();
  const double tn = t.norm(), n = x.z();
  Vec3 y;
  if (tn <= p.mu * n) {
    y = x;
  } else if (p.mu * tn <= -n) {
    y.setZero();  // in the polar cone
  } else {
    const double along = (p.mu * tn + n) / (1.0 + p.mu * p.mu);
    y << along * p.mu * t / tn, along;
  }
  const double fmax = p.fmin + p.range;
  if (y.z() >= p.fmin && y.z() <= fmax) return y;
  auto disk = [&](double normal) {
    const double radius = p.mu * normal;
    Vec3 d;
    d << (tn > radius ? Eigen::Vector2d(t * (radius / tn)) : t), normal;
    return d;
  };
  const Vec3 low = disk(p.fmin);
  if (!std::isfinite(fmax)) return low;
  const Vec3 high = disk(fmax);
  return (low - x).squaredNorm() <= (high - x).squaredNorm() ? low : high;
}

}  // namespace polystance::internal
