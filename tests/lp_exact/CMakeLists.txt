polystance_add_test(lp_exact_test SOURCES exact_lp_test.cc DEPS polystance::lp_exact)
