polystance_add_test(geometry_test
  SOURCES convex_hull_3_test.cc outer_polytope_3_test.cc hv_conversion_test.cc double_description_test.cc
  DEPS polystance::geometry)
