#pragma once
/// \file The robust CoM polyhedron in exact rational arithmetic (DESIGN.md §3 "exact path";
/// spec/exact_polyhedron.md EXP-*): the same RecursiveProjection as the floating path, over
/// CGAL::Gmpq, with exact hulls and cuts and an exact support oracle. GMP-free: exact numbers come
/// out as rational strings "p/q" beside their doubles.
///
/// What "exact" means here: the robust LP of a stance is built once in double (its cone generators
/// R_i(μ cos θ_k, μ sin θ_k, 1) are irrational in general); the exact path computes
///   S = {c ∈ box : c' = (c − o)/L satisfies the LP's constraints for some λ'}
/// exactly for that double data (every double is a dyadic rational), with the box bounds of c'
/// taken exactly from the scenario's box (not from their rounded doubles).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "polystance/core/scenario.h"
#include "polystance/geometry/polytope_3.h"
#include "polystance/stability/recursive_projection.h"

namespace polystance {

/// How each exact support value is obtained (EXP-002).
enum class ExactSupportPath {
  /// Fast certified path: a floating simplex solves the query; its optimal basis is recomputed in
  /// rationals (x_B = B⁻¹(b − N x_N), y = B⁻ᵀc_B); primal and dual feasible ⇒ exactly optimal;
  /// otherwise the exact simplex continues from that basis (a fallback, counted).
  kCertified,
  /// The exact simplex alone, warm-started from its previous exact optimal basis.
  kExactSimplex,
};
const char* ToString(ExactSupportPath path);

/// Which loop chooses the directions (EXP-001).
enum class ExactLoop {
  /// The floating RecursiveProjection chooses unit directions d; every answer is the exact one for
  /// d (support_path), fed back rounded; at the end the exact inner hull of the exact support
  /// points and the exact outer cut by every (d, h(d)) are built once. Exact I ⊆ S ⊆ O; the gap is
  /// computed exactly (it can differ from the floating loop's stopping estimate by rounding).
  kFloatingCertified,
  /// RecursiveProjection<CGAL::Gmpq>: exact facet normals, exact hull and cuts at every iteration
  /// (the reference; much slower: the rationals grow with every cut).
  kExact,
};
const char* ToString(ExactLoop loop);

struct ExactPolyhedronOptions {
  /// ε, iteration cap and measure as for double; the tolerances are unused (exact tests are exact).
  ProjectionOptions projection;
  ExactLoop loop = ExactLoop::kFloatingCertified;
  ExactSupportPath support_path = ExactSupportPath::kCertified;
  /// kFloatingCertified (EXP-005): the exact result from short numbers — inner vertices that are
  /// double roundings of the exact support points pulled by 1e−9 towards their centroid, each
  /// proved in S by the exact membership LP (else the exact point), and cuts whose offsets are the
  /// exact support values rounded up to doubles. Still exactly I ⊆ S ⊆ O, at a fraction of the
  /// exact-geometry cost. Only with a positive precision or relative precision: at precision 0
  /// (I = O = S exactly for a polytope), or when false, the exact support points and values.
  bool short_coordinates = true;
  /// kCertified (EXP-006): between the double and the exact simplex, a long double simplex
  /// (optimality tolerance 0) re-solves the query warm from the double basis, and its final basis
  /// is given to the exact simplex (the double basis when the long double solve fails). Fewer exact
  /// pivots; the exact simplex still proves optimality, so the answers are the same exact optima.
  bool precision_boost = true;
  /// Cap on exact simplex iterations per query (a query over the cap fails: status numerical_failure).
  int max_exact_iterations = 100000;
  bool Validate(std::string* why) const;
};

/// A polytope with exact coordinates: `rounded` holds the nearest doubles (unit normals), the
/// strings the exact values; vertices[k] ↔ rounded.vertices[k], halfspaces[k] ↔ rounded.halfspaces[k]
/// with nᵀc ≤ b for (n_x, n_y, n_z, b) exact (n not normalized).
struct ExactPolytope {
  geometry::Polytope3d rounded;
  std::vector<std::array<std::string, 3>> vertices;
  std::vector<std::array<std::string, 4>> halfspaces;
  std::string volume = "0";
  double volume_value = 0.0;
};

struct ExactPolyhedron {
  std::string stance;
  ProjectionStatus status = ProjectionStatus::kNotRun;
  std::string message = "ComputeExactPolyhedron was not called.";
  ExactPolytope inner;  ///< I = conv(exact support points) ⊆ S, exactly
  ExactPolytope outer;  ///< O = box ∩ {dᵀc ≤ h(d)} ⊇ S, exactly
  std::string gap_volume = "0";  ///< vol(O) − vol(I), exact
  double gap_volume_value = 0.0;
  int affine_dimension = 3;
  int iterations = 0;
  int support_queries = 0;
  int final_facets = 0;
  /// kCertified: queries whose given basis (double, or long double with precision_boost) was
  /// exactly optimal, i.e. 0 exact iterations / that needed exact pivots.
  int certified_queries = 0;
  int fallback_queries = 0;
  /// kFloatingCertified: inner vertices that are certified double roundings of the exact support
  /// points (the others are the exact points themselves, EXP-005).
  int rounded_inner_points = 0;
  /// Of those, the ones proved in S by a tetrahedron of exact support points (no membership LP).
  int tetrahedron_proved_points = 0;
  long exact_iterations = 0;   ///< exact simplex iterations over all queries
  long float_iterations = 0;   ///< floating simplex iterations (kCertified)
  double float_lp_ms = 0.0;    ///< time in the floating LPs (kCertified)
  /// precision_boost: the queries that ran the long double solve, those whose double basis the
  /// exact attempt did not settle (EXP-007).
  int boost_queries = 0;
  long boost_iterations = 0;   ///< long double simplex iterations (precision_boost, EXP-006)
  double boost_lp_ms = 0.0;    ///< time in the long double LPs (precision_boost)
  double exact_lp_ms = 0.0;    ///< time in the exact LPs (recomputation and pivots)
  double exact_geometry_ms = 0.0;  ///< kFloatingCertified: the final exact hull and cuts
  double time_ms = 0.0;        ///< the whole computation
  std::string BriefReport() const;
};

/// Computes the exact robust polyhedron of stance `stance_index` (EXP-001). Throws
/// std::out_of_range for a bad index; invalid options give status kInvalidOptions.
ExactPolyhedron ComputeExactPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                       const ExactPolyhedronOptions& options = {});

}  // namespace polystance
