#pragma once
/// \file Number-type traits of the simplex: how to test finiteness, take |x|, and the default
/// tolerances. A new Scalar (e.g. an exact rational, issue 4) plugs in by specialising this struct;
/// an exact type sets every tolerance to zero.

#include <algorithm>
#include <cmath>
#include <limits>

namespace polystance {

template <class Scalar>
struct LpScalarTraits;  // specialise for each number type the solver is instantiated with

namespace internal {
/// The members the binary floating types (double, long double) share.
template <class T>
struct FloatingLpScalarTraits {
  static constexpr bool kExact = false;
  static T Infinity() { return std::numeric_limits<T>::infinity(); }
  static bool IsFinite(T x) { return std::isfinite(x); }
  static bool IsNan(T x) { return std::isnan(x); }
  static T Abs(T x) { return std::abs(x); }
  static double ToDouble(T x) { return static_cast<double>(x); }
  /// The type's rounding unit (2⁻⁵² for double, 2⁻⁶³ for x87 long double; exact as a double): the
  /// rounding floor of a computed reduced cost is a multiple of it (LP-010, LP-016).
  static constexpr double Epsilon() { return static_cast<double>(std::numeric_limits<T>::epsilon()); }
  /// Row equilibration factor for a row whose largest |entry| is `row_max`: 2^−e with
  /// e = round(log2 row_max) clamped to [−1000, 1000] so the factor stays finite (1 for a zero
  /// row). An exact type may return 1.
  static T RowScale(T row_max) {
    if (!(row_max > T(0)) || !std::isfinite(row_max)) return T(1);
    const long e = std::clamp(std::lround(std::log2(row_max)), -1000L, 1000L);
    return std::ldexp(T(1), -static_cast<int>(e));
  }
  /// Default Options::refactor_interval: eta updates between factorizations.
  static int RefactorInterval() { return 64; }
  /// An infeasible verdict needs a Farkas certificate with relative gap above this (LP-008).
  static double CertificateTolerance() { return 1e-9; }
};
}  // namespace internal

template <>
struct LpScalarTraits<double> : internal::FloatingLpScalarTraits<double> {
  // Default tolerances, used as the defaults of Simplex<double>::Options (see there for formulas).
  static double PrimalFeasibilityTolerance() { return 1e-9; }
  static double OptimalityTolerance() { return 1e-9; }
  static double PivotTolerance() { return 1e-9; }
  static double SingularTolerance() { return 1e-11; }
  static double ResidualTolerance() { return 1e-9; }
  static double PivotAgreementTolerance() { return 1e-7; }
  static double DegenerateStepTolerance() { return 1e-12; }
};

/// x87 extended precision (64-bit mantissa on x86-64; LP-016): the precision boost between the
/// double and the exact simplex (EXP-006). Feasibility and optimality 1e−12 where double has 1e−9,
/// the degenerate step 1e−15; the structural tolerances (pivot, singular, residual, agreement) as
/// double.
template <>
struct LpScalarTraits<long double> : internal::FloatingLpScalarTraits<long double> {
  static long double PrimalFeasibilityTolerance() { return 1e-12L; }
  static long double OptimalityTolerance() { return 1e-12L; }
  static long double PivotTolerance() { return 1e-9L; }
  static long double SingularTolerance() { return 1e-11L; }
  static long double ResidualTolerance() { return 1e-9L; }
  static long double PivotAgreementTolerance() { return 1e-7L; }
  static long double DegenerateStepTolerance() { return 1e-15L; }
};

}  // namespace polystance
