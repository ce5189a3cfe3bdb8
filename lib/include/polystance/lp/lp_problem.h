#pragma once
/// \file A linear program in bounded standard form  min cᵀx  s.t.  A x = b,  l ≤ x ≤ u
/// (LP-001), its outcome statuses and a simplex basis.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "polystance/lp/lp_traits.h"

namespace polystance {

/// Dense LP data. Bounds may be infinite (l_j = −∞, u_j = +∞); A, b, c must be finite.
template <class Scalar>
struct LpProblem {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix A;      ///< m × n
  Vector b;      ///< m
  Vector c;      ///< n
  Vector lower;  ///< n, entries in [−∞, +∞)
  Vector upper;  ///< n, entries in (−∞, +∞], lower ≤ upper

  Eigen::Index rows() const { return A.rows(); }
  Eigen::Index cols() const { return A.cols(); }
  /// Throws std::invalid_argument naming the member (`A`, `b`, `c`, `lower`, `upper`) when sizes
  /// disagree, a value of A, b, c is not finite, a bound is NaN, l_j = +∞, u_j = −∞ or l_j > u_j
  /// (LP-001).
  void CheckContract() const;
};

/// The same LP in another floating type, entry by entry (double → long double is exact; LP-016).
template <class To, class From>
LpProblem<To> CastLpProblem(const LpProblem<From>& p) {
  LpProblem<To> out;
  out.A = p.A.template cast<To>();
  out.b = p.b.template cast<To>();
  out.c = p.c.template cast<To>();
  out.lower = p.lower.template cast<To>();
  out.upper = p.upper.template cast<To>();
  return out;
}

/// Outcome of a solve (LP-002). Snake_case names via ToString.
enum class LpStatus {
  kOptimal,
  kInfeasible,
  kUnbounded,
  kIterationLimit,
  kNumericalFailure,
  kInvalidOptions,
  kNotRun
};
const char* ToString(LpStatus status);

/// Status of one variable in a basis. A nonbasic free variable (no finite bound) sits at 0.
enum class VariableStatus : std::uint8_t { kBasic, kAtLower, kAtUpper, kFree };
const char* ToString(VariableStatus status);

/// A simplex basis of the solver's extended system [A I](x; a) = b, where a are m artificial
/// variables fixed at 0 (LP-006): exactly m entries of `structural` ∪ `artificial` are kBasic.
struct LpBasis {
  std::vector<VariableStatus> structural;  ///< n
  std::vector<VariableStatus> artificial;  ///< m
  bool empty() const { return structural.empty() && artificial.empty(); }
  bool operator==(const LpBasis&) const = default;
};

template <class Scalar>
void LpProblem<Scalar>::CheckContract() const {
  using Traits = LpScalarTraits<Scalar>;
  auto fail = [](const std::string& what, const std::string& why) {
    throw std::invalid_argument(what + ": " + why);
  };
  const Eigen::Index m = A.rows(), n = A.cols();
  if (b.size() != m) fail("b", "must have A.rows() = " + std::to_string(m) + " entries");
  if (c.size() != n) fail("c", "must have A.cols() = " + std::to_string(n) + " entries");
  if (lower.size() != n) fail("lower", "must have A.cols() = " + std::to_string(n) + " entries");
  if (upper.size() != n) fail("upper", "must have A.cols() = " + std::to_string(n) + " entries");
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < m; ++i)
      if (!Traits::IsFinite(A(i, j)))
        fail("A", "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite");
  for (Eigen::Index i = 0; i < m; ++i)
    if (!Traits::IsFinite(b[i])) fail("b", "entry " + std::to_string(i) + " is not finite");
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::string at = " " + std::to_string(j);
    if (!Traits::IsFinite(c[j])) fail("c", "entry" + at + " is not finite");
    if (Traits::IsNan(lower[j])) fail("lower", "entry" + at + " is NaN");
    if (Traits::IsNan(upper[j])) fail("upper", "entry" + at + " is NaN");
    if (!Traits::IsFinite(lower[j]) && lower[j] > Scalar(0)) fail("lower", "entry" + at + " is +inf");
    if (!Traits::IsFinite(upper[j]) && upper[j] < Scalar(0)) fail("upper", "entry" + at + " is -inf");
    if (lower[j] > upper[j]) fail("lower", "entry" + at + " exceeds upper");
  }
}

}  // namespace polystance
