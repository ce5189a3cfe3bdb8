#pragma once
/// \file The CWC polyhedron in exact rational arithmetic (spec/cwc.md CWC-007): the algorithm of
/// stability/cwc_core.h over CGAL::Gmpq, on the stance's robust LP data (its generator columns
/// (g_ik, ρ_i × g_ik), required forces w'_j and normal-force bounds fmin/F, fmax/F as the doubles
/// the LP holds, each an exact dyadic rational). It computes exactly the set S of the exact
/// projection (spec/exact_polyhedron.md): S = {c ∈ box : (w'_j, c' × w'_j) ∈ W' ∀ j},
/// c' = (c − o)/L. GMP-free: exact numbers come out as "p/q" strings beside their doubles.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "polystance/core/scenario.h"
#include "polystance/stability/cwc.h"
#include "polystance/stability_exact/exact_polyhedron.h"

namespace polystance {

struct ExactCwcPolyhedron {
  CwcStatus status = CwcStatus::kNotRun;
  std::string message = "ComputeExactCwcPolyhedron was not called.";
  std::string stance;
  int cwc_generators = 0;        ///< generators of the (lifted) cone fed to the double description
  int lifted_coordinates = 0;    ///< m: points with fmin > 0 or fmax < ∞ (CWC-005)
  int cwc_facets = 0;
  int cwc_equalities = 0;
  int candidate_halfspaces = 0;
  /// P ∩ box exactly: vertices, faces and the halfspaces of its faces (box faces included).
  ExactPolytope polytope;
  /// The irredundant halfspaces of P without the box: (n_x, n_y, n_z, b) exact, nᵀc ≤ b, n not
  /// normalized; `rounded_halfspaces` the same with unit normals in double.
  std::vector<std::array<std::string, 4>> halfspaces;
  std::vector<geometry::Halfspace3<double>> rounded_halfspaces;
  bool touches_box = false;
  geometry::DdSummary dd;
  double dd_time_ms = 0.0, intersection_time_ms = 0.0, time_ms = 0.0;
  std::string BriefReport() const;
};

/// The exact CWC polyhedron of stance `stance_index` (CWC-007). Throws std::out_of_range for a
/// bad index; invalid options give kInvalidOptions without computing (dd.relative_tolerance and
/// geometry_tolerance are unused: exact tests are exact).
ExactCwcPolyhedron ComputeExactCwcPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                             const CwcOptions& options = {});

/// Whether every vertex of `inner` satisfies every halfspace of `outer` (inner ⊆ outer for convex
/// polytopes), decided in rationals from their exact strings; on false, *why names the first
/// vertex and halfspace that fail. Throws std::invalid_argument on a string that is not a rational.
bool ExactlyWithin(const ExactPolytope& inner, const ExactPolytope& outer, std::string* why = nullptr);

}  // namespace polystance
