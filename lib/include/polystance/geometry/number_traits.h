#pragma once
/// \file The number-type interface every geometry algorithm is written against (spec GEO-001).
///
/// An algorithm templated on `T` only uses + − × ÷, comparisons, construction from `int`, and
/// `NumberTraits<T>`. For an exact field (GMP rationals) every predicate is decided exactly and all
/// tolerances are zero; for `double` a predicate `s > 0` becomes `s > τ` with τ documented per
/// algorithm (a relative epsilon times a length scale of the input).

#include <cmath>
#include <limits>

namespace polystance::geometry {

/// Primary template: left undefined so that an unsupported number type fails to compile.
/// A specialization provides
///   kExact             true when arithmetic is exact (tolerances are then 0),
///   ToDouble(x)        nearest double,
///   FromDouble(x)      the value of a double (exact for rationals),
///   Tolerance(rel, L)  the absolute tolerance rel·L for floating types, 0 for exact ones.
template <class T>
struct NumberTraits;

template <>
struct NumberTraits<double> {
  static constexpr bool kExact = false;
  static double ToDouble(double x) { return x; }
  static double FromDouble(double x) { return x; }
  static double Tolerance(double relative, double length_scale) { return relative * length_scale; }
};

/// |x| for any ordered field.
template <class T>
T Abs(const T& x) {
  return x < T(0) ? T(-x) : x;
}

/// Whether a double is finite (used to reject non-finite input at the public boundary).
inline bool IsFinite(double x) { return std::isfinite(x); }

}  // namespace polystance::geometry
