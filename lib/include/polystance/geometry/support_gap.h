#pragma once
/// \file Support gaps between the inner hull and the outer polytope (spec GEO-012): for an inner
/// facet nᵀx ≤ b, gap = max over outer vertices v of nᵀv − b. The recursive projection refines the
/// facet with the largest gap; a gap ≤ τ means the facet is already a facet of the outer polytope.

#include <cmath>
#include <vector>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/outer_polytope_3.h"

namespace polystance::geometry {

template <class T>
struct SupportGap {
  T slack{0};             ///< max_v nᵀv − b in the facet's own scaling (a distance for double)
  double distance = 0.0;  ///< slack / |n| in double, comparable across facets for any T
  int outer_vertex = -1;  ///< the maximizing outer vertex (−1 if the outer polytope is empty)
};

/// gaps->at(k) is the gap of inner.facets()[k]; the vector is resized, its storage reused. Cost
/// O(F·V): one dot product per (inner facet, outer vertex) pair.
template <class T>
void ComputeSupportGaps(const ConvexHull3<T>& inner, const OuterPolytope3<T>& outer,
                        std::vector<SupportGap<T>>* gaps) {
  const auto& facets = inner.facets();
  gaps->resize(facets.size());
  for (std::size_t k = 0; k < facets.size(); ++k) {
    SupportGap<T>& g = (*gaps)[k];
    g.slack = outer.MaxSlack(facets[k].normal, facets[k].offset, &g.outer_vertex);
    if constexpr (NumberTraits<T>::kExact) {
      const double len = std::sqrt(NumberTraits<T>::ToDouble(SquaredNorm(facets[k].normal)));
      g.distance = NumberTraits<T>::ToDouble(g.slack) / len;
    } else {
      g.distance = g.slack;
    }
  }
}

/// Index of the non-final facet with the largest gap distance (first on ties), or −1 if every
/// facet is final.
template <class T>
int LargestGapFacet(const ConvexHull3<T>& inner, const std::vector<SupportGap<T>>& gaps) {
  int best = -1;
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    if (inner.facets()[k].final) continue;
    if (best < 0 || gaps[best].distance < gaps[k].distance) best = static_cast<int>(k);
  }
  return best;
}

}  // namespace polystance::geometry
