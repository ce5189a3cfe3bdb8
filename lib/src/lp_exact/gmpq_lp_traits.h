#pragma once
/// \file LpScalarTraits for CGAL::Gmpq: the exact instantiation of Simplex<Scalar> (LPX-001).
/// Private to the lp_exact module: CGAL headers compile slowly and stay in its .cc files.

#include <CGAL/Gmpq.h>

#include <cmath>
#include <limits>
#include <string>

#include "polystance/lp/lp_problem.h"
#include "lp_exact/fraction_free_lu.h"
#include "polystance/lp/simplex.h"

namespace polystance {

/// Rationals have no ∞: the bounds ±∞ are stored as the sentinels ±2^4096, beyond every value a
/// double converts to (|x| < 2^1024), and IsFinite(x) ⇔ |x| < 2^4096. The sentinel never enters
/// arithmetic: the simplex reads a bound only through HasLower/HasUpper. All tolerances are 0.
template <>
struct LpScalarTraits<CGAL::Gmpq> {
  using Q = CGAL::Gmpq;
  static constexpr bool kExact = true;
  /// Bareiss factorization and solves over integers with a common denominator (LPX-013).
  using BasisFactor = internal::FractionFreeLu;
  static const Q& Infinity() {
    static const Q kInfinity = Sentinel();
    return kInfinity;
  }
  static const Q& MinusInfinity() {
    static const Q kMinusInfinity = -Sentinel();
    return kMinusInfinity;
  }
  static bool IsFinite(const Q& x) { return x < Infinity() && MinusInfinity() < x; }
  static bool IsNan(const Q&) { return false; }
  static Q Abs(const Q& x) { return x.sign() == CGAL::NEGATIVE ? -x : x; }
  /// CGAL::to_double (mpq_get_d: within one ulp, toward zero); ±∞ for the sentinels.
  static double ToDouble(const Q& x) {
    if (!IsFinite(x)) return x.sign() == CGAL::NEGATIVE ? -std::numeric_limits<double>::infinity()
                                                        : std::numeric_limits<double>::infinity();
    return CGAL::to_double(x);
  }
  static Q RowScale(const Q&) { return Q(1); }
  static Q PrimalFeasibilityTolerance() { return Q(0); }
  static Q OptimalityTolerance() { return Q(0); }
  static Q PivotTolerance() { return Q(0); }
  static Q SingularTolerance() { return Q(0); }
  static Q ResidualTolerance() { return Q(0); }
  static Q PivotAgreementTolerance() { return Q(0); }
  static Q DegenerateStepTolerance() { return Q(0); }
  /// A fresh fraction-free factorization costs less than applying rational etas (LPX-013).
  static int RefactorInterval() { return 1; }
  static double CertificateTolerance() { return 0.0; }

 private:
  static Q Sentinel() {
    Q s(1);
    mpz_mul_2exp(mpq_numref(s.mpq()), mpq_numref(s.mpq()), 4096);
    return s;
  }
};

extern template class Simplex<CGAL::Gmpq>;

namespace internal {

using Rational = CGAL::Gmpq;
using RationalVector = Eigen::Matrix<Rational, Eigen::Dynamic, 1>;

/// Exact: every finite double is a dyadic rational; ±∞ become the sentinels.
inline Rational ToRational(double x) {
  using T = LpScalarTraits<Rational>;
  if (std::isinf(x)) return x > 0 ? T::Infinity() : T::MinusInfinity();
  return Rational(x);
}

/// One LP in the three arithmetics of ExactLp (LPX-015): the exact data, and the same data rounded
/// to double (the floating solve) and to long double (the precision boost, LPX-014).
struct ExactLpData {
  LpProblem<Rational> exact;
  LpProblem<double> floating;
  LpProblem<long double> extended;
};

/// "p/q" in lowest terms, or "p" for an integer.
std::string RationalString(const Rational& x);

}  // namespace internal
}  // namespace polystance
