polystance_add_test(lp_simplex_test SOURCES simplex_test.cc DEPS polystance::lp)
# Counts malloc calls with a malloc interposer, so it is its own binary (and skips under ASan).
polystance_add_test(lp_allocation_test SOURCES allocation_test.cc DEPS polystance::lp)
