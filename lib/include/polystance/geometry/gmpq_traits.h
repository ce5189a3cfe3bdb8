#pragma once
/// \file NumberTraits for CGAL::Gmpq (GMP rationals): the exact instantiation of the geometry
/// templates (spec GEO-021). CGAL headers compile slowly: include this in as few translation
/// units as possible; the including target links CGAL::CGAL (which brings GMP).

#include <CGAL/Gmpq.h>

#include "polystance/geometry/number_traits.h"

namespace polystance::geometry {

template <>
struct NumberTraits<CGAL::Gmpq> {
  static constexpr bool kExact = true;
  static double ToDouble(const CGAL::Gmpq& x) { return CGAL::to_double(x); }
  /// Exact: every finite double is a dyadic rational.
  static CGAL::Gmpq FromDouble(double x) { return CGAL::Gmpq(x); }
  static CGAL::Gmpq Tolerance(double, double) { return CGAL::Gmpq(0); }
};

}  // namespace polystance::geometry
