#pragma once
/// \file H ↔ V conversions for bounded polytopes in R³ (spec GEO-013 … GEO-015).
///
/// H → V: the halfspaces cut a box one by one (OuterPolytope3), which also yields redundancy
/// removal (the input halfspaces that end up as facets). V → H: the hull of the points, with
/// coplanar triangles merged into polygonal facets.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/outer_polytope_3.h"
#include "polystance/geometry/polytope_3.h"

namespace polystance::geometry {

enum class ConversionStatus {
  kNotRun,          ///< not computed
  kOk,              ///< a full-dimensional polytope
  kEmpty,           ///< H → V: the intersection is empty or flat within τ
  kDegenerate,      ///< V → H: the points do not span R³ (GEO-002)
  kInvalidOptions,  ///< the options failed Validate()
};

std::string ToString(ConversionStatus status);

template <class T>
struct HalfspaceIntersection3 {
  ConversionStatus status = ConversionStatus::kNotRun;
  /// The polytope (box ∩ halfspaces); a halfspace's tag is its input index, or the box face
  /// (origin kBox).
  Polytope3<T> polytope;
  /// Ascending input indices of the halfspaces that are facets (the irredundant subsystem).
  std::vector<int> irredundant;
  /// Some box face is a facet: the input system alone may be unbounded, or the box too small.
  bool touches_box = false;
};

/// Vertices and facets of {x ∈ box : n_iᵀx ≤ b_i}. Throws std::invalid_argument (naming the box
/// or `halfspaces[i]`) on non-finite data, an empty box or a zero normal.
template <class T>
HalfspaceIntersection3<T> IntersectHalfspaces(const std::vector<Halfspace3<T>>& halfspaces,
                                              const Vec3T<T>& box_min, const Vec3T<T>& box_max,
                                              const OuterOptions& options = {}) {
  HalfspaceIntersection3<T> out;
  std::string why;
  if (!options.Validate(&why)) {
    out.status = ConversionStatus::kInvalidOptions;
    return out;
  }
  OuterPolytope3<T> poly(box_min, box_max, options);
  for (std::size_t i = 0; i < halfspaces.size(); ++i) {
    try {
      if (poly.Cut(halfspaces[i].normal, halfspaces[i].offset, static_cast<std::int64_t>(i)).status ==
          CutStatus::kEmpty) {
        out.status = ConversionStatus::kEmpty;
        return out;
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("halfspaces[" + std::to_string(i) + "]: " + e.what());
    }
  }
  out.status = ConversionStatus::kOk;
  out.polytope = poly.ToPolytope();
  for (const auto& h : poly.halfspaces()) {
    if (h.origin == HalfspaceOrigin::kBox) {
      out.touches_box = true;
    } else {
      out.irredundant.push_back(static_cast<int>(h.tag));
    }
  }
  std::sort(out.irredundant.begin(), out.irredundant.end());
  return out;
}

/// The input halfspaces that define facets of their intersection with the box (ascending
/// indices): duplicates keep the first copy; halfspaces touching only an edge or a vertex, or not
/// at all, are removed.
template <class T>
std::vector<int> IrredundantHalfspaces(const std::vector<Halfspace3<T>>& halfspaces,
                                       const Vec3T<T>& box_min, const Vec3T<T>& box_max,
                                       const OuterOptions& options = {}) {
  return IntersectHalfspaces(halfspaces, box_min, box_max, options).irredundant;
}

template <class T>
struct PointsHull3 {
  ConversionStatus status = ConversionStatus::kNotRun;
  Polytope3<T> polytope;  ///< extreme points, merged polygonal facets and their halfspaces
  /// Input points the double hull refused (kNumericalFailure, GEO-003) even on retry: they may lie
  /// up to their distance outside; 0 for exact T and for ordinary inputs.
  int refused_points = 0;
};

/// The facets of conv(points) (V → H). Throws std::invalid_argument naming `points[i]` if not
/// finite.
template <class T>
PointsHull3<T> HullOfPoints(const std::vector<Vec3T<T>>& points, const HullOptions& options = {}) {
  PointsHull3<T> out;
  ConvexHull3<T> hull(options);
  switch (hull.Build(points)) {
    case HullStatus::kOk:
      out.status = ConversionStatus::kOk;
      out.polytope = hull.ToPolytope();
      out.refused_points = hull.numerical_failures();
      break;
    case HullStatus::kInvalidOptions:
      out.status = ConversionStatus::kInvalidOptions;
      break;
    default:
      out.status = ConversionStatus::kDegenerate;
      break;
  }
  return out;
}

}  // namespace polystance::geometry
