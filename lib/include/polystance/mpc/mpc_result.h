#pragma once
/// \file Options, statuses and results of the polyhedron MPC (spec/mpc.md MPC-003, MPC-009 …).

#include <string>
#include <vector>

#include "polystance/core/scenario.h"
#include "polystance/core/types.h"
#include "polystance/mpc/timing.h"

namespace polystance::mpc {

/// Timing search ([paper] §III-B; MPC-011 … MPC-013).
enum class TimingSearch {
  kMintim,      ///< [paper] Algorithm 1: τ_1 ascending, τ_N descending from K, break on infeasibility
  kExhaustive,  ///< every staircase of MPC-008: the optimality reference
  kFast,        ///< branch and bound over timing intervals: the exhaustive optimum, proved
};

/// Which QP is solved for a fixed timing (MPC-009, MPC-010).
enum class QpFormulation {
  kSparse,     ///< states and jerks as variables, dynamics as equalities, fixed sparsity pattern
  kCondensed,  ///< X = Φx0 + ΨU, jerks only, dense ([paper] eq. 16–23)
};

/// Which QP solver runs the QPs (both see the same QpProblem).
enum class QpBackend {
  kInteriorPoint,  ///< QpIpmSolver: one Setup per formulation, Update + Solve per QP
  kActiveSet,      ///< QpActiveSetSolver (dense Goldfarb–Idnani): the paper-like baseline
  /// The same on the condensed QP with constraint generation (MPC-019): solve with a working set
  /// of stage rows, add the most violated row of each step and block, repeat; exact optimum.
  kActiveSetLazy,
};

enum class MpcStatus {
  kOk,                ///< a feasible timing was found; its trajectory is optimal for the search
  kInfeasible,        ///< infeasible start, or no candidate timing is feasible; `message` says why
  kNumericalFailure,  ///< every candidate QP failed numerically (none proved infeasible or solved)
  kInvalidOptions,    ///< MpcOptions::Validate failed; nothing ran
  kNotRun,            ///< Solve was not called
};

std::string ToString(TimingSearch search);
std::string ToString(QpFormulation formulation);
std::string ToString(MpcStatus status);
std::string ToString(QpBackend backend);
/// Parses "mintim" | "exhaustive" | "fast"; false otherwise.
bool ParseTimingSearch(const std::string& text, TimingSearch* search);

struct MpcOptions {
  double dt = 0.15;            ///< step [s]; x_{k+1} = A(dt) x_k + B(dt) u_k
  int horizon = 10;            ///< K: steps k = 1..K are optimized
  int lookahead = 2;           ///< N: switches ahead of N0 (fewer near the last stance)
  double state_weight = 1.0;   ///< Wx in ‖X − X̄‖²_Wx (Wx = state_weight·I₉ₖ)
  double jerk_weight = 1e-4;   ///< Wu in Wu‖U‖²; > 0 keeps the QP strictly convex
  TimingSearch search = TimingSearch::kFast;
  QpFormulation formulation = QpFormulation::kSparse;
  QpBackend backend = QpBackend::kInteriorPoint;
  /// Start check (MPC-014): c_0 ∈ P_{N0} and c̈_0 ∈ G_{N0} up to this violation [m, m/s²].
  double start_tolerance = 1e-7;
  /// Branch and bound prunes a family when its bound ≥ best − prune_tolerance·(1 + |best|).
  double prune_tolerance = 1e-9;
  /// fast: solve the timing read off the root relaxation first (MPC-013), the incumbent that
  /// usually proves optimality at once (bound = its cost); false runs plain branch and bound.
  bool fast_incumbent = true;
  /// QP tolerances handed to the interior point (eps_abs = eps_rel).
  double qp_tolerance = 1e-9;

  /// dt, weights, horizon, lookahead from a scenario's MPC settings; the rest default.
  static MpcOptions FromSettings(const MpcSettings& settings);
  /// False with the reason when dt ≤ 0, K < 1, N ∉ 0..kMaxLookahead, Wx ≤ 0, Wu ≤ 0, a
  /// tolerance is not positive and finite, or kActiveSetLazy is asked with the sparse formulation.
  bool Validate(std::string* why) const;
};

/// One point k = 0..K of the trajectory (DESIGN.md §8).
struct TrajectoryPoint {
  double t = 0.0;        ///< k·dt [s]
  Vec3 c = Vec3::Zero();
  Vec3 cd = Vec3::Zero();
  Vec3 cdd = Vec3::Zero();
  Vec3 jerk = Vec3::Zero();  ///< u_k applied from k to k+1 (zero at k = K)
  int stance = 0;            ///< N0 + #{j : τ_j < k}
};

struct MpcResult {
  MpcStatus status = MpcStatus::kNotRun;
  std::string message = "Solve was not called.";
  TimingSearch search = TimingSearch::kFast;
  QpFormulation formulation = QpFormulation::kSparse;
  QpBackend backend = QpBackend::kInteriorPoint;
  int start_stance = 0;
  Timing timings;             ///< τ_1..τ_N of the returned trajectory (MPC-006)
  double cost = 0.0;          ///< ‖X − X̄‖²_Wx + Wu‖U‖² over k = 1..K (MPC-003)
  std::vector<TrajectoryPoint> trajectory;  ///< K+1 points when kOk, empty otherwise
  int qp_solves = 0;          ///< QPs solved (candidates and relaxations)
  int qp_infeasible = 0;      ///< of which proved infeasible
  int qp_failed = 0;          ///< of which neither solved nor proved infeasible
  int relaxations = 0;        ///< of which branch-and-bound relaxations (fast only)
  int lazy_rounds = 0;        ///< reduced QPs solved by kActiveSetLazy (≥ 1 per QP)
  int candidates = 0;         ///< size of the search space (MPC-008 / MPC-011)
  double time_ms = 0.0;       ///< wall time of the search, without building the solver

  /// One line: `ok: timings (3, 15), cost 0.1234, 42 QPs (7 infeasible) in 3.1 ms`.
  std::string BriefReport() const;
};

}  // namespace polystance::mpc
