#pragma once
/// \file The axis-aligned box every CoM polyhedron is intersected with (P may be unbounded).

#include "polystance/core/types.h"

namespace polystance {

struct ComBox {
  /// Throws std::invalid_argument unless min < max componentwise and all values are finite.
  ComBox(const Vec3& min, const Vec3& max);

  const Vec3& min() const { return min_; }
  const Vec3& max() const { return max_; }
  bool Contains(const Vec3& c, double margin = 0.0) const;  ///< min − margin ≤ c ≤ max + margin
  Vec3 Center() const { return 0.5 * (min_ + max_); }
  bool operator==(const ComBox&) const = default;

 private:
  Vec3 min_, max_;
};

}  // namespace polystance
