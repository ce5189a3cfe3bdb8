#pragma once
/// \file The polyhedron MPC for one cycle: given (x0, N0, target), the optimal CoM trajectory
/// over K steps and the transition timings of the next N stances (spec/mpc.md MPC-009 … MPC-014).
///
/// Usage: construct once per stance plan and options (validates the stances, prepares the
/// relaxation bounds of the fast search); Solve() every cycle. The QP pattern depends only on K
/// and the largest stage sizes over the plan, so each formulation runs one symbolic analysis
/// (QpIpmSolver::Setup) for the solver's lifetime and only numeric updates afterwards; the
/// search loops write values in place and do not allocate.

#include <memory>
#include <vector>

#include "polystance/core/scenario.h"
#include "polystance/mpc/mpc_result.h"
#include "polystance/mpc/stance_constraints.h"
#include "polystance/mpc/timing.h"

namespace polystance::mpc {

namespace internal {
struct MpcWorkspace;
}

class MpcSolver {
 public:
  /// Throws std::invalid_argument naming `stances[i].field` (MPC-004) or `stances` when empty.
  /// Invalid options are not an exception: Solve() then returns kInvalidOptions.
  MpcSolver(std::vector<StanceConstraints> stances, const MpcOptions& options);
  ~MpcSolver();
  MpcSolver(const MpcSolver&) = delete;
  MpcSolver& operator=(const MpcSolver&) = delete;

  /// Runs options().search from the start state x0 in stance `start_stance` (an index into the
  /// stances) toward `target`. Throws std::invalid_argument naming `start_stance`, `x0` or
  /// `target` for an index out of range or a non-finite value.
  const MpcResult& Solve(const ComState& x0, int start_stance, const Vec3& target);
  /// The same, restricted to timings with τ_1 ≥ earliest_switch (MPC-016: an end-effector still
  /// moving keeps the current stance at least that many steps). Throws std::invalid_argument
  /// naming `earliest_switch` unless 0 ≤ earliest_switch ≤ K.
  const MpcResult& Solve(const ComState& x0, int start_stance, const Vec3& target, int earliest_switch);

  /// Solves the QP of one fixed timing (MPC-006) with the given formulation (MPC-009, MPC-010):
  /// kOk with the trajectory, or kInfeasible. Throws std::invalid_argument for an invalid timing.
  const MpcResult& SolveTiming(const ComState& x0, int start_stance, const Vec3& target, const Timing& timing,
                               QpFormulation formulation);
  /// The same with an explicit backend.
  const MpcResult& SolveTiming(const ComState& x0, int start_stance, const Vec3& target, const Timing& timing,
                               QpFormulation formulation, QpBackend backend);

  /// Changes the search or formulation without rebuilding (patterns depend on neither).
  void SetSearch(TimingSearch search) { options_.search = search; }
  void SetFormulation(QpFormulation formulation) { options_.formulation = formulation; }
  void SetBackend(QpBackend backend) { options_.backend = backend; }
  void SetFastIncumbent(bool on) { options_.fast_incumbent = on; }

  const MpcResult& result() const { return result_; }
  const MpcOptions& options() const { return options_; }
  const std::vector<StanceConstraints>& stances() const { return stances_; }
  /// N' = min(N, S − 1 − N0): the switches that exist ahead of N0.
  int EffectiveLookahead(int start_stance) const;
  /// Number of QpIpmSolver::Setup calls so far (one per formulation ever used).
  int symbolic_setups() const;

 private:
  const MpcResult& SolveInternal(const ComState& x0, int start_stance, const Vec3& target, const Timing* fixed,
                                 QpFormulation formulation, QpBackend backend, int earliest_switch = 0);

  std::vector<StanceConstraints> stances_;
  MpcOptions options_;
  std::unique_ptr<internal::MpcWorkspace> work_;
  MpcResult result_;
};

}  // namespace polystance::mpc
