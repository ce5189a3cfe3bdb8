#pragma once
/// \file The robust CoM polyhedron as an intersection of prisms (spec/stability.md PRM-*), a
/// second algorithm beside the recursive projection, much cheaper per query.
///
/// The robust condition decouples over the vertices a_j of G: each has its own contact forces, and
/// its Newton–Euler equations Σ f = w_j, Σ r × f = c × w_j (w_j = m(a_j − g)) see c only through
/// c × w_j, which does not change along w_j. So P = ∩_j P_j with P_j = Q_j ⊕ ℝw_j a prism over a
/// convex polygon Q_j in the plane ⊥ w_j, and P ∩ box = ∩_j (prism over the shadow S_j of P_j ∩ box
/// along w_j) ∩ box. Each S_j is found by the 2D recursive projection (Bretl & Lall) with the LP of
/// vertex j alone (6 equality rows instead of 6V), and
///   inner = box ∩ ∩_j prism(conv of S_j's support points) ⊆ P ∩ box ⊆ box ∩ ∩_j prism(outer_j) = outer.
/// A point of outer \ inner lies in some (outer_j \ inner_j) ⊕ ℝw_j inside the box, so
///   vol(outer) − vol(inner) ≤ Σ_j area(outer_j \ inner_j) · ℓ_j,   ℓ_j = box extent along w_j,
/// which drives the refinement: the edge with the largest area·ℓ_j is queried next.

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "polystance/core/scenario.h"
#include "polystance/stability/robust_polyhedron.h"

namespace polystance {

/// The shadow of P_j ∩ box along w_j, in the orthonormal frame (e1, e2) of the plane ⊥ w_j
/// (p = (e1ᵀc, e2ᵀc)).
struct VertexShadow {
  Vec3 axis = Vec3::UnitZ();  ///< w_j / ‖w_j‖
  Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  bool unconstrained = false;  ///< w_j = 0 and the zero wrench is feasible: P_j = ℝ³
  /// Support points, counter-clockwise, with their directions and values h(d) = dᵀp (2D).
  std::vector<Eigen::Vector2d> points, directions;
  std::vector<double> values;
  double area_gap = 0.0;  ///< area(outer_j) − area(inner_j) bound: Σ of the open edges' triangles
  int queries = 0;
};

/// The prism method's result: the same RobustPolyhedron as the projection (its `projection` field
/// holds status, inner, outer, volumes and counts; support_points stays empty, because the 2D
/// support points are robust for one vertex of G only), plus the shadows.
struct PrismPolyhedron {
  RobustPolyhedron polyhedron;
  std::vector<VertexShadow> shadows;
  double volume_gap_bound = 0.0;  ///< Σ_j area gap_j · ℓ_j ≥ vol(outer) − vol(inner)
};

/// Computes the robust polyhedron of stance `stance_index` as an intersection of prisms with
/// `options.projection` (precision ε on vol(outer) − vol(inner), max_iterations = queries after the
/// initial three per vertex, final_tolerance, geometry_tolerance) and `options.lp`. Throws
/// std::out_of_range for a bad index; invalid options give kInvalidOptions without computing.
PrismPolyhedron ComputePrismPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                       const RobustPolyhedronOptions& options = {});

namespace internal {
/// ComputePrismPolyhedron, with the Hausdorff distance between inner and outer measured only when
/// `measure_hausdorff` (else it stays 0): ComputeRobustPolyhedron measures it after the
/// certification margin has scaled both polytopes, so measuring it here too would be wasted.
PrismPolyhedron ComputePrismPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                       const RobustPolyhedronOptions& options, bool measure_hausdorff);
}  // namespace internal

}  // namespace polystance
