#pragma once
/// \file Synthetic stance plans for the MPC tests and benchmarks, until the stability module
/// provides real polyhedra: overlapping polyhedra along a path, each the intersection of the
/// tangent halfspaces of an ellipsoid (every tangent plane is a facet), or plain boxes.

#include <cmath>
#include <vector>

#include "polystance/core/acceleration_polytope.h"
#include "polystance/mpc/stance_constraints.h"

namespace polystance::testing {

/// G = conv{±a e_x, ±a e_y, ±a e_z}: an octahedron (vertical extent).
inline AccelerationPolytope OctahedronG(double a) {
  std::vector<Vec3> v;
  for (int i = 0; i < 3; ++i) {
    Vec3 e = Vec3::Zero();
    e[i] = a;
    v.push_back(e);
    v.push_back(-e);
  }
  return AccelerationPolytope(v);
}

/// [paper] eq. 26: G = conv{±a e_x, ±a e_y}, planar (c̈_z = 0).
inline AccelerationPolytope PaperSquareG(double a) {
  return AccelerationPolytope({Vec3(a, 0, 0), Vec3(-a, 0, 0), Vec3(0, a, 0), Vec3(0, -a, 0)});
}

/// {c : n_iᵀ(c − center) ≤ √(Σ_a r_a² n_{i,a}²)} for `facets` directions n_i on a Fibonacci
/// sphere: circumscribes the ellipsoid with semi-axes `radii`; all `facets` rows are facets.
inline mpc::StanceConstraints TangentPolyhedronStance(const Vec3& center, const Vec3& radii, int facets,
                                                      const AccelerationPolytope& g) {
  mpc::RowMatrix3 h(facets, 3);
  Eigen::VectorXd b(facets);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < facets; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / facets;
    const double r = std::sqrt(1.0 - z * z);
    const Vec3 n(r * std::cos(golden * i), r * std::sin(golden * i), z);
    h.row(i) = n.transpose();
    b[i] = n.dot(center) + std::sqrt((radii.array() * radii.array() * n.array() * n.array()).sum());
  }
  return mpc::MakeStanceConstraints(h, b, g);
}

inline mpc::StanceConstraints BoxStance(const Vec3& lo, const Vec3& hi, const AccelerationPolytope& g) {
  mpc::RowMatrix3 h;
  Eigen::VectorXd b;
  mpc::BoxHRep(lo, hi, &h, &b);
  return mpc::MakeStanceConstraints(h, b, g);
}

/// The centre of stance i of TangentPolyhedronPath.
inline Vec3 PathCenter(int i, double spacing, double rise) {
  return Vec3(i * spacing, (i % 2 == 0 ? 0.05 : -0.05), 0.8 + rise * i);
}

/// `count` tangent polyhedra centred at (i·spacing, 0.05·(−1)^i, 0.8 + rise·i) with semi-axes
/// `radii`; consecutive ones overlap when spacing < 2·radii.x.
inline std::vector<mpc::StanceConstraints> TangentPolyhedronPath(int count, int facets, double spacing,
                                                                 const Vec3& radii, double rise,
                                                                 const AccelerationPolytope& g) {
  std::vector<mpc::StanceConstraints> out;
  for (int i = 0; i < count; ++i) {
    out.push_back(TangentPolyhedronStance(PathCenter(i, spacing, rise), radii, facets, g));
  }
  return out;
}

}  // namespace polystance::testing
