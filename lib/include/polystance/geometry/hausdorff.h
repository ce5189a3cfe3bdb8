#pragma once
/// \file Distances between convex polytopes in double (spec GEO-016).
///
/// d_H(A, B) = max(max_{a ∈ vert A} d(a, B), max_{b ∈ vert B} d(b, A)). This is exact for convex
/// polytopes: x ↦ d(x, B) is convex, so its maximum over A is attained at a vertex of A.
/// d(p, B) is computed by face enumeration: 0 if p satisfies every halfspace of B, else the
/// minimum over B's polygonal faces of the distance to the face (projection on the plane if it
/// falls inside the polygon, else the nearest point of its edges). Only the faces whose halfspace p
/// violates can hold the nearest point, so only those are searched.

#include "polystance/geometry/polytope_3.h"

namespace polystance::geometry {

/// Euclidean distance from p to the polytope (0 inside); *closest receives the nearest point.
/// Throws std::invalid_argument naming `polytope` if it is empty.
double DistanceToPolytope(const Vec3d& p, const Polytope3d& polytope, Vec3d* closest = nullptr);

struct HausdorffDistance3 {
  double distance = 0.0;  ///< max(a_to_b, b_to_a)
  double a_to_b = 0.0;    ///< max over vertices a of A of d(a, B)
  double b_to_a = 0.0;
  Vec3d witness;          ///< the vertex attaining `distance`
  bool witness_in_a = true;
};

/// Throws std::invalid_argument naming `a` or `b` if empty.
HausdorffDistance3 Hausdorff(const Polytope3d& a, const Polytope3d& b);

}  // namespace polystance::geometry
