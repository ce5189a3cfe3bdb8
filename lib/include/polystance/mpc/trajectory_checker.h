#pragma once
/// \file Independent re-check of an MPC result from the data (spec/mpc.md MPC-015): dynamics
/// re-integrated from the jerks alone, every constraint of every step, the staircase of the
/// timings, and the cost recomputed. Uses none of the solver's matrices.

#include <string>
#include <vector>

#include "polystance/core/scenario.h"
#include "polystance/mpc/mpc_result.h"
#include "polystance/mpc/stance_constraints.h"

namespace polystance::mpc {

struct CheckTolerances {
  double state = 1e-8;        ///< |x_k − integrated x_k| ≤ state·(1 + |x_k|)
  double constraint = 1e-6;   ///< h c_k − b ≤ constraint (unit rows, metres or m/s²)
  double cost_relative = 1e-7;  ///< |cost − recomputed| ≤ cost_relative·(1 + recomputed)
};

struct TrajectoryCheck {
  bool ok = false;
  std::vector<std::string> failures;  ///< one line each, e.g. `k = 4: h_p row 12 violated by 3e-3`
  double recomputed_cost = 0.0;
  double max_state_error = 0.0;
  double max_violation = 0.0;         ///< over every constraint of steps 0..K (equalities: |·|)
  std::string Report() const;         ///< "ok" or the failures, one per line
};

/// Checks `result` (status kOk) for the problem (stances, options, x0, N0, target).
TrajectoryCheck CheckTrajectory(const std::vector<StanceConstraints>& stances, const MpcOptions& options,
                                const ComState& x0, int start_stance, const Vec3& target,
                                const MpcResult& result, const CheckTolerances& tolerances = {});

/// Cost MPC-003 of a trajectory, recomputed from its points: Σ_{k=1}^{K} Wx(‖c_k − c̄‖² + ‖ċ_k‖² +
/// ‖c̈_k‖²) + Wu Σ_{k=0}^{K−1} ‖u_k‖².
double TrajectoryCost(const std::vector<TrajectoryPoint>& trajectory, const Vec3& target,
                      double state_weight, double jerk_weight);

}  // namespace polystance::mpc
