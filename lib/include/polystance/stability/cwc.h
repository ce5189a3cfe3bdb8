#pragma once
/// \file The robust CoM polyhedron by the contact wrench cone (DESIGN.md §2 "CWC method",
/// spec/cwc.md CWC-*): an algorithm independent of the recursive projection, used to cross-check it.
///
/// W = cone{(g_ik, (r_i − o)/L × g_ik)} ⊂ R⁶ over points i and generators k; its face form
/// H_f w_f + H_τ w_τ ≤ 0 (and equalities) by double description; then
/// P = ∩_j {c : H_f w_j + H_τ (c' × w_j) ≤ 0} ∩ box with c' = (c − o)/L. Since
/// h_τᵀ(c' × w) = (w × h_τ)ᵀ c' (c × w = −[w]× c), each row is a halfspace in c.
/// With force bounds (fmin > 0 or fmax < ∞ on m points) W is a Minkowski sum of polytopes and
/// cones, lifted to a cone in R^{6+m} (CWC-005): rows become H_f w + H_τ w_τ ≤ β. The algorithm is
/// stability/cwc_core.h, over double here and over rationals in stability_exact/exact_cwc.h.

#include <string>
#include <vector>

#include "polystance/core/scenario.h"
#include "polystance/geometry/double_description.h"
#include "polystance/geometry/polytope_3.h"

namespace polystance {

enum class CwcStatus {
  kNotRun,                  ///< not computed
  kOk,                      ///< P ∩ box is full-dimensional (touches_box says if the box cuts it)
  kEmpty,                   ///< no robust CoM in the box, even with the offsets relaxed by δ
  kDegenerate,              ///< P ∩ box is flat: empty as given, non-empty with offsets relaxed by δ
  kNumericalFailure,        ///< the double description failed (over dd.max_rays: the message says so)
  kInvalidOptions,          ///< CwcOptions::Validate failed
};

/// snake_case name: "ok", "empty", "degenerate", "numerical_failure", …
const char* ToString(CwcStatus status);

struct CwcOptions {
  /// Zero test |aᵀr| ≤ tol ‖a‖₁ ‖r‖∞ in the (6 + m)-D double description; at most 100,000 rays per
  /// intermediate cone (wall_push, the largest sample, reaches 41,819 in ~30 s; the pair tests grow
  /// about cubically), over which the result is numerical_failure (CWC-006).
  geometry::DdOptions dd = [] {
    geometry::DdOptions o;
    o.max_rays = 100'000;
    return o;
  }();
  double geometry_tolerance = 1e-10; ///< τ = tol · box diagonal for the halfspace intersection
  /// δ = relaxation · L for the empty/degenerate test (L the model's length scale).
  double degenerate_relaxation = 1e-7;
  bool Validate(std::string* why) const;
};

struct CwcPolyhedron {
  CwcStatus status = CwcStatus::kNotRun;
  std::string message = "ComputeCwcPolyhedron was not called.";
  std::string stance;
  int cwc_generators = 0;   ///< generators of the (lifted) cone fed to the double description
  int lifted_coordinates = 0;  ///< m: points with fmin > 0 or fmax < ∞, one lifted coordinate each
  int cwc_facets = 0;       ///< inequalities of W's face form
  int cwc_equalities = 0;   ///< equalities (W not full-dimensional)
  int candidate_halfspaces = 0;  ///< rows (facet, vertex of G) with a non-zero normal in c
  /// The irredundant halfspaces nᵀc ≤ b of P (unit n), without the box.
  std::vector<geometry::Halfspace3<double>> halfspaces;
  /// P ∩ box: vertices, faces, halfspaces (box faces have origin kBox).
  geometry::Polytope3d polytope;
  double volume = 0.0;
  bool touches_box = false;  ///< a box face is a facet (P alone may be unbounded)
  geometry::DdSummary dd;
  double dd_time_ms = 0.0, intersection_time_ms = 0.0, time_ms = 0.0;
  std::string BriefReport() const;
};

/// The CWC polyhedron of stance `stance_index`. Throws std::out_of_range for a bad index; invalid
/// options give kInvalidOptions without computing.
CwcPolyhedron ComputeCwcPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                   const CwcOptions& options = {});

}  // namespace polystance
