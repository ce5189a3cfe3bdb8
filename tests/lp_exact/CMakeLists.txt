polystance_add_test(lp_exact_test SOURCES exact_lp_test.cc DEPS polystance::lp_exact)
polystance_add_test(exact_lp_scaled_test SOURCES exact_lp_scaled_test.cc DEPS polystance::lp_exact)
polystance_add_test(fraction_free_lu_test SOURCES fraction_free_lu_test.cc DEPS polystance::lp_exact)
polystance_add_test(basis_certifier_test SOURCES basis_certifier_test.cc DEPS polystance::lp_exact)
