# The MPC module: CoM model, per-stance constraints, timings, trajectory checker.
polystance_add_module(mpc
  SOURCES com_model.cc stance_constraints.cc timing.cc mpc_result.cc trajectory_checker.cc
  DEPS polystance::core polystance::geometry Eigen3::Eigen)
