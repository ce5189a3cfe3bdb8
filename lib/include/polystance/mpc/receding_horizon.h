#pragma once
/// \file Receding-horizon driver and the reduced-model closed loop (spec/mpc.md MPC-016 …
/// MPC-018): the MPC takes (x0, N0) and returns c, ċ, c̈ and the next timings ([paper] fig. 3);
/// a point mass follows it, the jerk integrated at the control rate, the MPC re-solved at its own
/// rate, and the stance index advanced by the FSM rules of [paper] §IV.

#include <string>
#include <vector>

#include "polystance/core/stance.h"
#include "polystance/mpc/mpc_solver.h"

namespace polystance::mpc {

/// Where the MPC aims (MPC-017).
enum class TargetPolicy {
  kWindowCentre,  ///< centre of the last stance in the window N0 + N', or `final_target` once the
                  ///< last stance is in the window
  kFinalTarget,   ///< always `final_target` (the paper's choice; can stall, DESIGN.md §4)
  kNextCentre,    ///< centre of stance N0 + 1 (the one the FSM waits for), `final_target` in
                  ///< the last stance: forces entry into a thin next polyhedron
};

std::string ToString(TargetPolicy policy);

/// What the MPC sends to the controller each cycle (MPC-016).
struct MpcCommand {
  MpcStatus status = MpcStatus::kNotRun;
  std::string message;
  ComState next;           ///< planned (c, ċ, c̈) at t + dt (trajectory point k = 1)
  Vec3 jerk = Vec3::Zero();  ///< u_0, to apply from now
  Timing timings;          ///< τ (MPC-006) of the plan
  /// Time from now at which stance N0 + j + 1 first applies, (τ_j + 1)·dt, or +inf beyond the
  /// horizon; size N.
  std::vector<double> switch_times;
  Vec3 target = Vec3::Zero();
  double time_ms = 0.0;
};

class RecedingHorizon {
 public:
  /// `centres[i]` is the point aimed at for stance i under kWindowCentre (default: the mean of the
  /// polyhedron's vertices, an interior point); `final_target` the end point. Throws
  /// std::invalid_argument as MpcSolver, or naming `centres` for a wrong size.
  RecedingHorizon(std::vector<StanceConstraints> stances, const MpcOptions& options, const Vec3& final_target,
                  TargetPolicy policy = TargetPolicy::kWindowCentre, std::vector<Vec3> centres = {});

  /// One cycle from (x0, N0); τ_1 ≥ earliest_switch.
  const MpcCommand& Step(const ComState& x0, int start_stance, int earliest_switch = 0);
  /// The target the policy gives for start stance N0.
  Vec3 TargetFor(int start_stance) const;

  MpcSolver& solver() { return solver_; }
  const MpcCommand& command() const { return command_; }
  const std::vector<Vec3>& centres() const { return centres_; }

 private:
  MpcSolver solver_;
  Vec3 final_target_;
  TargetPolicy policy_;
  std::vector<Vec3> centres_;
  MpcCommand command_;
};

/// Closed-loop options (MPC-018).
struct ClosedLoopOptions {
  double control_dt = 0.005;   ///< jerk integration step [s] (200 Hz): x ← A(h)x + B(h)u
  double mpc_period = 0.05;    ///< re-solve every mpc_period [s] (20 Hz); a multiple of control_dt
  double max_time = 60.0;      ///< give up after this much simulated time [s]
  double min_swing_time = 0.3; ///< an end-effector motion lasts at least this long [s]
  double inside_margin = 1e-9; ///< "inside P" means H_P c ≤ b_P + margin
  double settle_speed = 1e-3;  ///< done when in the last stance and |ċ| below this [m/s]
  bool Validate(std::string* why) const;
};

struct ClosedLoopSample {
  double t = 0.0;
  ComState x;
  Vec3 jerk = Vec3::Zero();
  int stance = 0;
};

enum class ClosedLoopStatus {
  kReachedLastStance,  ///< FSM reached the last stance and the CoM settled
  kMpcFailed,          ///< an MPC cycle had no plan and no previous plan was left to follow
  kTimeout,            ///< max_time elapsed first
  kInvalidOptions,
  kNotRun,
};

std::string ToString(ClosedLoopStatus status);

struct ClosedLoopResult {
  ClosedLoopStatus status = ClosedLoopStatus::kNotRun;
  std::string message;
  std::vector<ClosedLoopSample> samples;  ///< every control step
  std::vector<double> switch_times;       ///< time at which the FSM entered stance 1, 2, …
  int mpc_cycles = 0;
  int mpc_failures = 0;                   ///< cycles without a plan (the previous plan was kept)
  long qp_solves = 0;
  double max_mpc_ms = 0.0;
  double mean_mpc_ms = 0.0;
  /// max over control steps of max_i (h_i c(t) − b_i) for the FSM's current stance [m].
  double max_violation = 0.0;
  std::string BriefReport() const;
};

/// Runs the reduced-model closed loop from `x0` in stance 0 (MPC-018). `actions[i]` is how stance
/// i is reached (kAdd: a contact is placed, which takes an end-effector motion; kRemove: a
/// contact is released); size = number of stances.
ClosedLoopResult RunClosedLoop(RecedingHorizon& mpc, const std::vector<StanceAction>& actions, const ComState& x0,
                               const ClosedLoopOptions& options = {});

}  // namespace polystance::mpc
