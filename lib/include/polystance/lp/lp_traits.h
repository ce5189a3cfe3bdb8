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

template <>
struct LpScalarTraits<double> {
  static constexpr bool kExact = false;
  static double Infinity() { return std::numeric_limits<double>::infinity(); }
  static bool IsFinite(double x) { return std::isfinite(x); }
  static bool IsNan(double x) { return std::isnan(x); }
  static double Abs(double x) { return std::abs(x); }
  static double ToDouble(double x) { return x; }
  /// Row equilibration factor for a row whose largest |entry| is `row_max`: 2^−e with
  /// e = round(log2 row_max) clamped to [−1000, 1000] so the factor stays finite (1 for a zero
  /// row). An exact type may return 1.
  static double RowScale(double row_max) {
    if (!(row_max > 0.0) || !std::isfinite(row_max)) return 1.0;
    const long e = std::clamp(std::lround(std::log2(row_max)), -1000L, 1000L);
    return std::ldexp(1.0, -static_cast<int>(e));
  }
  // Default tolerances, used as the defaults of Simplex<double>::Options (see there for formulas).
  static double PrimalFeasibilityTolerance() { return 1e-9; }
  static double OptimalityTolerance() { return 1e-9; }
  static double PivotTolerance() { return 1e-9; }
  static double SingularTolerance() { return 1e-11; }
  static double ResidualTolerance() { return 1e-9; }
  static double PivotAgreementTolerance() { return 1e-7; }
  static double DegenerateStepTolerance() { return 1e-12; }
  /// Default Options::refactor_interval: eta updates between factorizations.
  static int RefactorInterval() { return 64; }
  /// An infeasible verdict needs a Farkas certificate with relative gap above this (LP-008).
  static double CertificateTolerance() { return 1e-9; }
};

}  // namespace polystance
