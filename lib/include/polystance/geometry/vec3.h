#pragma once
/// \file A minimal 3-vector over any number type (Eigen needs NumTraits for exotic scalars; the
/// geometry algorithms need only these few operations), with conversions to Eigen for double.

#include <Eigen/Core>
#include <array>
#include <utility>

#include "polystance/geometry/number_traits.h"

namespace polystance::geometry {

template <class T>
struct Vec3T {
  T x{0}, y{0}, z{0};

  Vec3T() = default;
  Vec3T(T x_in, T y_in, T z_in) : x(std::move(x_in)), y(std::move(y_in)), z(std::move(z_in)) {}

  const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }

  friend Vec3T operator+(const Vec3T& a, const Vec3T& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3T operator-(const Vec3T& a, const Vec3T& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3T operator-(const Vec3T& a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3T operator*(const T& s, const Vec3T& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend Vec3T operator/(const Vec3T& a, const T& s) { return {a.x / s, a.y / s, a.z / s}; }
  friend bool operator==(const Vec3T& a, const Vec3T& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend bool operator!=(const Vec3T& a, const Vec3T& b) { return !(a == b); }
};

template <class T>
T Dot(const Vec3T<T>& a, const Vec3T<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class T>
Vec3T<T> Cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class T>
T SquaredNorm(const Vec3T<T>& a) {
  return Dot(a, a);
}

/// Lexicographic order (x, then y, then z): a deterministic tie-breaker.
template <class T>
bool LexLess(const Vec3T<T>& a, const Vec3T<T>& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

template <class T>
Eigen::Vector3d ToEigen(const Vec3T<T>& a) {
  using Tr = NumberTraits<T>;
  return {Tr::ToDouble(a.x), Tr::ToDouble(a.y), Tr::ToDouble(a.z)};
}

template <class T>
Vec3T<T> FromEigen(const Eigen::Vector3d& a) {
  using Tr = NumberTraits<T>;
  return {Tr::FromDouble(a.x()), Tr::FromDouble(a.y()), Tr::FromDouble(a.z())};
}

template <class T>
bool AllFinite(const Vec3T<T>& a) {
  if constexpr (NumberTraits<T>::kExact) {
    return true;
  } else {
    return IsFinite(a.x) && IsFinite(a.y) && IsFinite(a.z);
  }
}

using Vec3d = Vec3T<double>;

}  // namespace polystance::geometry
