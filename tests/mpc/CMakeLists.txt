polystance_add_test(mpc_model_test SOURCES model_test.cc DEPS polystance::mpc)
polystance_add_test(mpc_timing_test SOURCES timing_test.cc DEPS polystance::mpc)
polystance_add_test(mpc_checker_test SOURCES checker_test.cc DEPS polystance::mpc)
polystance_add_test(mpc_solver_test SOURCES solver_test.cc DEPS polystance::mpc)
