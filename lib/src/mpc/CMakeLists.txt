# The MPC module: CoM model, per-stance constraints, timings, QPs and timing search, checker.
polystance_add_module(mpc
  SOURCES com_model.cc stance_constraints.cc timing.cc mpc_result.cc trajectory_checker.cc mpc_solver.cc receding_horizon.cc
  DEPS polystance::core polystance::geometry polystance::qp Eigen3::Eigen)
