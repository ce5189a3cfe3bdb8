#pragma once
/// \file The polytope G = conv{a_1..a_V} of CoM accelerations the robot must be able to realise.

#include <vector>

#include "polystance/core/types.h"

namespace polystance {

/// V-representation of G [m/s²]; lower-dimensional polytopes (a point, a segment, the planar
/// square of [paper] eq. 26) are allowed.
class AccelerationPolytope {
 public:
  /// Throws std::invalid_argument when `vertices` is empty or holds a non-finite value.
  explicit AccelerationPolytope(std::vector<Vec3> vertices);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  /// Affine dimension 0..3 of the vertex set: rank of (a_i − a_0) with singular values taken as
  /// zero below `tol` · max(1, max‖a_i‖) (SCN-015).
  int AffineDimension(double tol = 1e-9) const;

  bool operator==(const AccelerationPolytope&) const = default;

 private:
  std::vector<Vec3> vertices_;
};

}  // namespace polystance
