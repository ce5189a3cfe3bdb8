#pragma once
/// \file The definition of BuildRobustLp<Scalar> (STB-003, STB-011). Included by the translation
/// units that instantiate it: robust_lp.cc (double, long double) and the exact module (rationals).

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "polystance/stability/robust_lp.h"

namespace polystance {

template <class Scalar>
LpProblem<Scalar> BuildRobustLp(const RobustModel& model, RobustLpKind kind, const Vec3& com) {
  if (!com.allFinite()) throw std::invalid_argument("com: must be a finite 3-vector");
  using S = Scalar;
  using S3 = std::array<S, 3>;
  using Traits = LpScalarTraits<S>;
  const RobustLpLayout layout = LayoutOf(model, kind);
  const Eigen::Index v = static_cast<Eigen::Index>(model.num_vertices());
  const Eigen::Index p = static_cast<Eigen::Index>(model.num_points());
  const int k = model.friction_sides();
  const auto& bounded = model.bounded_points();
  const Eigen::Index nb = static_cast<Eigen::Index>(bounded.size());
  const S inf = Traits::Infinity();
  const S length(model.length_scale()), force(model.force_scale());
  const Vec3& origin = model.origin();
  // (x − o)/L per coordinate, each double converted to S first (exact for rationals).
  auto normalized = [&](const Vec3& x) {
    S3 out;
    for (int a = 0; a < 3; ++a) out[a] = (S(x[a]) - S(origin[a])) / length;
    return out;
  };
  // ρ × g with ρ in S and g the double generator; the component formulas of Eigen's cross, so the
  // double instantiation rounds as Vec3::cross does.
  auto cross = [](const S3& r, const Vec3& gd) {
    const S3 g = {S(gd.x()), S(gd.y()), S(gd.z())};
    return S3{r[1] * g[2] - r[2] * g[1], r[2] * g[0] - r[0] * g[2], r[0] * g[1] - r[1] * g[0]};
  };

  LpProblem<S> lp;
  lp.A = LpProblem<S>::Matrix::Zero(layout.rows, layout.cols);
  lp.b = LpProblem<S>::Vector::Zero(layout.rows);
  lp.c = LpProblem<S>::Vector::Zero(layout.cols);
  lp.lower = LpProblem<S>::Vector::Zero(layout.cols);
  lp.upper = LpProblem<S>::Vector::Constant(layout.cols, inf);
  const S3 box_min = normalized(model.box().min()), box_max = normalized(model.box().max()),
           fixed = normalized(com);
  for (int a = 0; a < 3; ++a) {
    lp.lower[a] = kind == RobustLpKind::kSupport ? box_min[a] : fixed[a];
    lp.upper[a] = kind == RobustLpKind::kSupport ? box_max[a] : fixed[a];
  }
  if (kind == RobustLpKind::kMargin) {
    lp.lower[layout.margin_column] = -inf;
    lp.upper[layout.margin_column] = S(1);
    lp.c[layout.margin_column] = S(-1);
  }
  std::vector<S3> rho(static_cast<std::size_t>(p));
  for (Eigen::Index i = 0; i < p; ++i) rho[i] = normalized(model.points()[i].position);
  for (Eigen::Index j = 0; j < v; ++j) {
    // Σ_i G_i λ'_ji = w'_j and Σ_i ρ_i × G_i λ'_ji + w'_j × c' = 0 (STB-003); w'_j × c' = [w'_j]× c'.
    const Vec3& wd = model.required_forces()[j];
    const S3 w = {S(wd.x()) / force, S(wd.y()) / force, S(wd.z()) / force};
    const Eigen::Index f = 6 * j, m = 6 * j + 3;
    for (int a = 0; a < 3; ++a) lp.b[f + a] = w[a];
    lp.A(m, 1) = -w[2], lp.A(m, 2) = w[1];
    lp.A(m + 1, 0) = w[2], lp.A(m + 1, 2) = -w[0];
    lp.A(m + 2, 0) = -w[1], lp.A(m + 2, 1) = w[0];
    for (Eigen::Index i = 0; i < p; ++i) {
      for (int g = 0; g < k; ++g) {
        const Eigen::Index col = layout.lambda_begin + (j * p + i) * k + g;
        const Vec3 gen = model.Generator(i, g);
        const S3 moment = cross(rho[i], gen);
        for (int a = 0; a < 3; ++a) {
          lp.A(f + a, col) = S(gen[a]);
          lp.A(m + a, col) = moment[a];
        }
      }
    }
    // fmin ≤ Σ_k λ_jik ≤ fmax through s'_jb = Σ_k λ'_jik with fmin/F ≤ s' ≤ fmax/F.
    for (Eigen::Index b = 0; b < nb; ++b) {
      const Eigen::Index row = 6 * v + j * nb + b;
      const Eigen::Index i = static_cast<Eigen::Index>(bounded[b]);
      for (int g = 0; g < k; ++g) lp.A(row, layout.lambda_begin + (j * p + i) * k + g) = S(1);
      const Eigen::Index slack = layout.slack_begin + j * nb + b;
      lp.A(row, slack) = S(-1);
      const NormalForceBounds& bounds = model.points()[i].bounds;
      lp.lower[slack] = S(bounds.min) / force;
      lp.upper[slack] = std::isfinite(bounds.max) ? S(S(bounds.max) / force) : inf;
    }
  }
  if (kind == RobustLpKind::kMargin) {
    // λ' = ν + t·1: the t column is the sum of all generator columns (STB-008).
    for (Eigen::Index col = layout.lambda_begin; col < layout.slack_begin; ++col)
      for (Eigen::Index row = 0; row < layout.rows; ++row)
        if (lp.A(row, col) != S(0)) lp.A(row, layout.margin_column) += lp.A(row, col);
  }
  return lp;
}

}  // namespace polystance
