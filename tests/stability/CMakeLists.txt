polystance_add_test(stability_robust_test SOURCES robust_test.cc DEPS polystance::stability)
