#pragma once
/// \file The robust LP with exact data (spec/stability.md STB-011): BuildRobustLp over rationals,
/// with its double and long double twins, for ExactLp (the verifier) and the exact support oracle.
/// Private to stability_exact: it needs CGAL::Gmpq.

#include "lp_exact/gmpq_lp_traits.h"
#include "polystance/stability/robust_lp.h"

namespace polystance {

extern template LpProblem<CGAL::Gmpq> BuildRobustLp<CGAL::Gmpq>(const RobustModel&, RobustLpKind, const Vec3&);

namespace internal {

/// BuildRobustLp<Gmpq>, <double> and <long double> of the same kind and com.
ExactLpData ExactRobustLpData(const RobustModel& model, RobustLpKind kind, const Vec3& com = Vec3::Zero());

}  // namespace internal
}  // namespace polystance
