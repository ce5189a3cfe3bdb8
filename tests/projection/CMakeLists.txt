polystance_add_test(recursive_projection_test SOURCES recursive_projection_test.cc DEPS polystance::geometry)
polystance_add_test(robust_polyhedron_test SOURCES robust_polyhedron_test.cc DEPS polystance::stability)
polystance_add_test(cwc_test SOURCES cwc_test.cc DEPS polystance::stability)
polystance_add_test(prism_polyhedron_test SOURCES prism_polyhedron_test.cc DEPS polystance::stability)
