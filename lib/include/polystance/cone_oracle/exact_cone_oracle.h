#pragma once
/// \file The exact-cone oracle (spec/cone_oracle.md ECO-*): for a CoM c, contact forces inside the
/// exact circular friction cones ‖f_t‖ ≤ μ nᵀf with fmin ≤ nᵀf ≤ fmax that balance every vertex a_j
/// of G (DESIGN.md §2), found by Levenberg–Marquardt (Ceres) on a parametrization whose every value
/// is a force in the cone, with the Newton–Euler equations as residuals. `found` comes with forces
/// that RobustModel::CheckWitness accepts, a proof that c is robust for the exact cones; `not found`
/// only says that the local solver did not reach the tolerance from its starting points.

#include <memory>
#include <string>
#include <vector>

#include "polystance/stability/robust_model.h"

namespace polystance {

/// Outcome of an oracle call (ECO-002).
enum class ExactConeStatus {
  kFound,           ///< every vertex of G balanced, the witness checks (a proof of exact-cone robustness)
  kNotFound,        ///< some vertex not balanced within the tolerance: no proof either way
  kInvalidOptions,  ///< ExactConeOptions::Validate failed; nothing was run
  kNotRun,
};
/// snake_case name: found, not_found, invalid_options, not_run.
const char* ToString(ExactConeStatus status);

struct ExactConeOptions {
  /// Number of deterministic starting points available (ECO-003).
  static constexpr int kMaxStarts = 4;
  /// Levenberg–Marquardt iterations per start (Ceres max_num_iterations).
  int max_iterations = 400;
  /// Starting points tried per vertex of G before giving up, 1..kMaxStarts, in ECO-003's order.
  int starts = kMaxStarts;
  /// Infeasible-start Newton steps on the cones' log-barrier with the Newton–Euler equations,
  /// from each start, before its Levenberg–Marquardt run (0: none) (ECO-003).
  int centering_iterations = 100;
  /// Per start, escapes from a stalled run (projected-gradient steps on the forces, then another
  /// Levenberg–Marquardt run) (ECO-003).
  int escapes = 3;
  /// Accelerated projected-gradient iterations per escape.
  int escape_iterations = 3000;
  /// Newton steps of the phase-I barrier method tried when every start failed (0: none) (ECO-007).
  int feasibility_iterations = 300;
  /// found needs CheckWitness's relative Newton–Euler residual ≤ this (STB-005's contract).
  double residual_tolerance = 1e-9;
  /// and CheckWitness's exact-cone violation ≤ this (the parametrization keeps it at rounding level).
  double cone_tolerance = 1e-12;
  /// False with `why` = "options.<field>: <reason>" when a field is out of range.
  bool Validate(std::string* why) const;
};

/// What the solver did for one vertex a_j of G.
struct ExactConeVertexSolve {
  bool found = false;
  int starts_tried = 0;               ///< starting points used (the last one found, or all failed)
  int iterations = 0;                 ///< Levenberg–Marquardt iterations over those starts and escapes
  int feasibility_steps = 0;          ///< Newton steps of the phase-I rescue (ECO-007); 0 if not run
  bool feasible_start = false;        ///< the phase-I rescue reached a strictly feasible point
  double newton_euler_residual = 0;   ///< of the forces kept for this vertex (STB-005 formula)
  double cone_violation = 0;
};

struct ExactConeResult {
  ExactConeStatus status = ExactConeStatus::kNotRun;
  std::string message = "FindExactConeForces was not called.";
  /// forces[j][i]: per vertex the forces that were found, or the best (lowest residual) tried.
  RobustWitness forces;
  /// RobustModel::CheckWitness(com, forces), recomputed from the data; decides the status.
  WitnessCheck check;
  std::vector<ExactConeVertexSolve> vertices;  ///< one per vertex of G
  int iterations = 0;                          ///< Levenberg–Marquardt iterations, all vertices and starts
  double time_ms = 0.0;                        ///< wall time of the call
  bool found() const { return status == ExactConeStatus::kFound; }
  std::string BriefReport() const;
};

/// Keeps the model, a Ceres problem sized for its contact points and the buffers, so that repeated
/// queries on one stance build nothing (ECO-006).
class ExactConeOracle {
 public:
  /// Throws std::invalid_argument ("options.<field>: …") if `options` fail Validate.
  explicit ExactConeOracle(RobustModel model, const ExactConeOptions& options = {});
  ~ExactConeOracle();
  ExactConeOracle(ExactConeOracle&&) noexcept;
  ExactConeOracle& operator=(ExactConeOracle&&) noexcept;

  const RobustModel& model() const;
  const ExactConeOptions& options() const;
  /// Exact-cone forces for CoM `com` [m] (ECO-001…ECO-005). Throws std::invalid_argument (`com`)
  /// unless it is finite. Deterministic: the same model, options and com give the same bits.
  ExactConeResult Find(const Vec3& com);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

/// One-shot oracle call. Throws std::invalid_argument (`com`) for a non-finite com; invalid
/// options give status kInvalidOptions with the reason, without solving.
ExactConeResult FindExactConeForces(const RobustModel& model, const Vec3& com, const ExactConeOptions& options = {});

}  // namespace polystance
