#pragma once
/// \file Exact verification of a robust-polyhedron result (spec/stability_exact.md VER-*): each
/// inner vertex robust, each outer halfspace valid, inner ⊆ outer, decided in rational arithmetic.
/// GMP-free: exact numbers come out as rational strings "p/q" beside their doubles.
///
/// What is verified: the robust LP of the stance is built in double (its linearized cone
/// generators R_i(μ cos θ_k, μ sin θ_k, 1) are irrational in general, so they are rounded), and
///   S = {c ∈ box : c' = (c − o)/L satisfies the LP's constraints for some λ' ≥ 0}
/// is decided exactly for that double data (every double is a dyadic rational): c' = (v − o)/L and
/// the box bounds of c' are exact rationals, never their roundings.

#include <array>
#include <string>
#include <vector>

#include "polystance/lp/simplex.h"
#include "polystance/lp_exact/exact_lp.h"
#include "polystance/stability/robust_model.h"
#include "polystance/stability/robust_polyhedron.h"

namespace polystance {

/// nᵀc ≤ offset, a halfspace of the claimed outer polytope; `from_box` marks a CoM-box face.
struct OuterHalfspace {
  Vec3 normal = Vec3::Zero();
  double offset = 0.0;
  bool from_box = false;
};

/// Why an item failed (VER-005); snake_case names via ToString.
enum class VerificationFailureKind {
  kVertexOutsideBox,    ///< an inner vertex lies outside the CoM box
  kVertexNotRobust,     ///< the exact LP at c' = (v − o)/L is infeasible (exact Farkas gap > 0)
  kHalfspaceInvalid,    ///< the exact max nᵀc over S exceeds the offset
  kNotContained,        ///< an inner vertex violates an outer halfspace: nᵀv > b exactly
  kNotEmpty,            ///< claimed empty, but the exact support LP is feasible
  kEmptySet,            ///< claimed nonempty with no inner vertex, but the exact support LP is infeasible
  kInvalidHalfspace,    ///< a normal that is zero or not finite, or a non-finite offset
  kExactSolveFailed,    ///< the exact simplex stopped without a verdict (iteration cap)
};
const char* ToString(VerificationFailureKind kind);

struct VerificationFailure {
  VerificationFailureKind kind = VerificationFailureKind::kExactSolveFailed;
  int vertex = -1;      ///< index into the inner vertices, or −1
  int halfspace = -1;   ///< index into the outer halfspaces, or −1
  std::string excess;   ///< exact amount of the violation (> 0): nᵀv − b, h − b, the Farkas gap…
  double excess_value = 0.0;
  std::string detail;   ///< one line with the exact numbers
  /// VER-010 (kHalfspaceInvalid, kNotEmpty): the check holds exactly once every generator weight
  /// is bounded by VerifierOptions::force_bound·F, so only larger forces make it fail.
  bool beyond_force_bound = false;
};

/// Evidence of a robust inner vertex (VER-002): exact generator weights and contact forces.
struct VertexEvidence {
  int vertex = -1;
  /// forces[j][i][a]: component a of the exact force [N] on unilateral point i for vertex a_j of G,
  /// f_ji = F · Σ_k λ'_jik g_ik, as rational strings.
  std::vector<std::vector<std::array<std::string, 3>>> forces;
  RobustWitness witness;  ///< the same forces rounded to double
  WitnessCheck check;     ///< model.CheckWitness of those doubles (an independent floating recheck)
};

/// Evidence of a valid outer halfspace (VER-003).
struct HalfspaceEvidence {
  int halfspace = -1;
  bool implied_by_box = false;  ///< an axis-aligned n with n_k·(box bound) ≤ b: no LP needed
  bool empty = false;           ///< S is empty (the support LP is exactly infeasible)
  std::string support;          ///< exact h = max nᵀc over S (its dual y bounds every feasible c)
  double support_value = 0.0;
  std::string slack;            ///< exact b − h ≥ 0
};

struct VerifierOptions {
  ExactLpOptions exact;             ///< the exact simplex (fallback) options
  Simplex<double>::Options lp;      ///< the floating twin whose bases are recomputed exactly
  bool keep_evidence = true;        ///< fill PolyhedronVerification::vertex_evidence / halfspace_evidence
  /// VER-010: an invalid outer halfspace or a nonempty "empty" S is checked again with every
  /// generator weight ≤ force_bound·F (F = model.force_scale()); 0 turns this diagnosis off.
  double force_bound = 1e3;
  /// False, with the reason in *why (`exact: …`, `lp: …`, `force_bound: …`), when either fails
  /// Validate or force_bound is not finite and ≥ 0.
  bool Validate(std::string* why) const;
};

/// Outcome of VerifyPolyhedron / VerifyEmptiness (VER-001).
struct PolyhedronVerification {
  bool certified = false;  ///< every check passed exactly (and the options were valid)
  std::string message = "VerifyPolyhedron was not called.";
  std::vector<VerificationFailure> failures;
  int checked_vertices = 0;
  int checked_halfspaces = 0;
  int containment_pairs = 0;
  int box_implied_halfspaces = 0;  ///< halfspaces shown valid by a box plane alone
  int exact_lps = 0;               ///< exact LPs solved
  int fast_certified = 0;          ///< of those, certified from the floating basis or Farkas y
  int fallbacks = 0;               ///< of those, the exact simplex had to pivot
  std::string emptiness_gap;       ///< VerifyEmptiness: the exact Farkas gap > 0
  /// VerifyClaim of a nonempty status with no inner vertex (VER-008): S ≠ ∅ was proved by the
  /// exact support LP's feasible point, `nonempty_point` (c, rational strings).
  bool nonemptiness_checked = false;
  std::array<std::string, 3> nonempty_point;
  Vec3 nonempty_point_value = Vec3::Zero();  ///< the same point rounded to double
  std::vector<VertexEvidence> vertex_evidence;
  std::vector<HalfspaceEvidence> halfspace_evidence;
  double time_ms = 0.0;
  std::string BriefReport() const;
};

/// Verifies a claimed polyhedron of `model` exactly (VER-001…VER-004): every inner vertex in the
/// box and robust, every outer halfspace valid over S, every (vertex, halfspace) pair nᵀv ≤ b.
/// Throws std::invalid_argument (`inner_vertices`) for a non-finite vertex.
PolyhedronVerification VerifyPolyhedron(const RobustModel& model, const std::vector<Vec3>& inner_vertices,
                                        const std::vector<OuterHalfspace>& outer_halfspaces,
                                        const VerifierOptions& options = {});

/// Verifies a claim "S is empty" (VER-006): the support LP with the exact box bounds is infeasible,
/// proved by an exact Farkas certificate (its gap in `emptiness_gap`).
PolyhedronVerification VerifyEmptiness(const RobustModel& model, const VerifierOptions& options = {});

/// Verifies what a result of `status` claims (VER-008): kEmpty — VerifyEmptiness; kOk,
/// kIterationLimit, kDegenerate — VerifyPolyhedron of the given vertices and halfspaces, and, when
/// there is no inner vertex to prove it (a degenerate result has none), S ≠ ∅ by the exact support
/// LP (infeasible ⇒ kEmptySet); a status that claims no polyhedron (kNumericalFailure,
/// kInvalidOptions, kNotRun) is not certified.
PolyhedronVerification VerifyClaim(const RobustModel& model, ProjectionStatus status,
                                   const std::vector<Vec3>& inner_vertices,
                                   const std::vector<OuterHalfspace>& outer_halfspaces,
                                   const VerifierOptions& options = {});

/// VerifyClaim of a floating result as returned by ComputeRobustPolyhedron for stance
/// `stance_index` of `scenario` (outer halfspaces of origin kBox marked `from_box`).
PolyhedronVerification VerifyRobustPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                              const RobustPolyhedron& result, const VerifierOptions& options = {});

}  // namespace polystance
