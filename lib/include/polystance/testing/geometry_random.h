#pragma once
/// \file Random point sets and cones for the geometry tests, properties and benchmarks.
/// Deterministic for a given seed (std::mt19937_64; the distributions are written out here so the
/// sequence does not depend on the standard library's distribution implementation).

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "polystance/geometry/vec3.h"

namespace polystance::testing {

/// Uniform in [lo, hi) from 53 random bits.
inline double UniformReal(std::mt19937_64& rng, double lo, double hi) {
  double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

/// n points uniform in the cube [−1, 1]³.
inline std::vector<geometry::Vec3d> RandomPointsInCube(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<geometry::Vec3d> out;
  for (int i = 0; i < n; ++i) {
    out.push_back({UniformReal(rng, -1, 1), UniformReal(rng, -1, 1), UniformReal(rng, -1, 1)});
  }
  return out;
}

/// n points on the unit sphere (normalized points of the cube, rejecting the centre region).
inline std::vector<geometry::Vec3d> RandomPointsOnSphere(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<geometry::Vec3d> out;
  while (static_cast<int>(out.size()) < n) {
    geometry::Vec3d p{UniformReal(rng, -1, 1), UniformReal(rng, -1, 1), UniformReal(rng, -1, 1)};
    double r2 = geometry::SquaredNorm(p);
    if (r2 > 1.0 || r2 < 1e-2) continue;
    out.push_back(p / std::sqrt(r2));
  }
  return out;
}

/// The 8 vertices of the box [lo, hi]³ (x fastest).
inline std::vector<geometry::Vec3d> CubeVertices(double lo = 0.0, double hi = 1.0) {
  std::vector<geometry::Vec3d> out;
  for (int k = 0; k < 8; ++k) {
    out.push_back({(k & 1) ? hi : lo, (k & 2) ? hi : lo, (k & 4) ? hi : lo});
  }
  return out;
}

}  // namespace polystance::testing
