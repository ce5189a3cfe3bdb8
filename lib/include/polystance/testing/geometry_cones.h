#pragma once
/// \file Contact-wrench-cone generators for the double-description tests and benchmarks.

#include <cmath>
#include <vector>

#include "polystance/geometry/vec3.h"

namespace polystance::testing {

/// Unit tangents (t1, t2) completing the unit normal n to a right-handed frame.
inline void TangentBasis(const geometry::Vec3d& n, geometry::Vec3d* t1, geometry::Vec3d* t2) {
  geometry::Vec3d a = std::abs(n.x) < 0.9 ? geometry::Vec3d{1, 0, 0} : geometry::Vec3d{0, 1, 0};
  geometry::Vec3d u = geometry::Cross(n, a);
  *t1 = u / std::sqrt(geometry::SquaredNorm(u));
  *t2 = geometry::Cross(n, *t1);
}

/// The 6D generators (f, r × f) of the wrenches of point contacts at `positions` with unit
/// `normals`, friction μ and the inner `sides`-sided linearization f = n + μ(cos θ_j t1 + sin θ_j t2),
/// θ_j = 2πj/sides.
inline std::vector<std::vector<double>> WrenchConeGenerators(
    const std::vector<geometry::Vec3d>& positions, const std::vector<geometry::Vec3d>& normals,
    double mu, int sides) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    geometry::Vec3d t1, t2;
    TangentBasis(normals[i], &t1, &t2);
    for (int j = 0; j < sides; ++j) {
      const double th = 2.0 * M_PI * j / sides;
      geometry::Vec3d f = normals[i] + mu * (std::cos(th) * t1 + std::sin(th) * t2);
      geometry::Vec3d tau = geometry::Cross(positions[i], f);
      out.push_back({f.x, f.y, f.z, tau.x, tau.y, tau.z});
    }
  }
  return out;
}

/// The stabiliplus-like four contacts of issue 3: two on the ground (normal +z), two on a wall
/// (normal −y).
inline void FourContacts(std::vector<geometry::Vec3d>* positions,
                         std::vector<geometry::Vec3d>* normals) {
  *positions = {{0.866, -0.5, 0}, {-0.866, -0.5, 0}, {0, 1, 1}, {0.5, 0.5, 0.5}};
  *normals = {{0, 0, 1}, {0, 0, 1}, {0, -1, 0}, {0, -1, 0}};
}

}  // namespace polystance::testing
