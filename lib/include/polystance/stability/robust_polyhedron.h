#pragma once
/// \file The robust CoM polyhedron of a stance (DESIGN.md §2–3; spec/stability.md RPH-*): the
/// recursive projection of P ∩ box with the robust-equilibrium LP as its support oracle.

#include <string>

#include "polystance/core/scenario.h"
#include "polystance/geometry/polytope_3.h"
#include "polystance/lp/simplex.h"
#include "polystance/stability/recursive_projection.h"

namespace polystance {

/// Which algorithm computes the polyhedron (RPH-006).
enum class PolyhedronMethod {
  kProjection,  ///< the paper's recursive projection in 3D with the full robust LP
  kPrisms,      ///< intersection of one prism per vertex of G, each by 2D projection (prism_polyhedron.h)
};
const char* ToString(PolyhedronMethod method);

struct RobustPolyhedronOptions {
  PolyhedronMethod method = PolyhedronMethod::kProjection;
  ProjectionOptions projection;       ///< precision ε, iteration cap, measure, tolerances
  /// The support LPs' options: the simplex defaults except optimality_tolerance τ = 1e−12. A
  /// tolerance-optimal value is below the exact support by up to ~τ·Σ|x_j| (LP-010); at 1e−9 that
  /// exceeded the certification margin on an outer offset (VER-007, random set 990: 4.6e−10 m).
  /// Phase 1 keeps τ₁ = 1e−9: it fixes no value, and at 1e−12 a degenerate one cycled (RPH-011).
  Simplex<double>::Options lp = [] {
    Simplex<double>::Options o;
    o.optimality_tolerance = 1e-12;
    return o;
  }();
  bool warm_start = true;             ///< reuse the previous optimal basis between directions
  /// Certification margin δ (spec/stability_exact.md VER-007): the reported inner polytope is
  /// scaled by (1 − δ) about its vertex centroid g (v ← g + (1 − δ)(v − g), offsets alike) and the
  /// outer by (1 + δ) about its own, so that LP vertices on ∂P up to rounding move strictly inside
  /// and floating support values rise above the exact ones: the result then passes the exact
  /// verifier. 0 reports the raw floating polytopes. Must be in [0, 1e−3].
  double certification_margin = 1e-9;
  bool Validate(std::string* why) const;
};

struct RobustPolyhedron {
  std::string stance;
  ProjectionResult<double> projection;  ///< status, inner ⊆ P ∩ box ⊆ outer, volumes, counts
  double hausdorff = 0.0;               ///< d_H(inner, outer) (inner ⊆ outer: max over outer vertices)
  long lp_iterations = 0;               ///< simplex iterations over all support queries
  int warm_started_queries = 0;
  double time_ms = 0.0;                 ///< the whole computation: model, LPs, geometry
  /// Convenience: the status of the projection.
  ProjectionStatus status() const { return projection.status; }
  std::string BriefReport() const;
};

/// Computes the robust polyhedron of stance `stance_index`. Throws std::out_of_range for a bad
/// index; invalid options give status kInvalidOptions without computing.
RobustPolyhedron ComputeRobustPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                         const RobustPolyhedronOptions& options = {});

}  // namespace polystance
