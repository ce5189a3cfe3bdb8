polystance_add_test(geometry_test
  SOURCES convex_hull_3_test.cc outer_polytope_3_test.cc hv_conversion_test.cc double_description_test.cc
  DEPS polystance::geometry)

# The exact (GMP rational) instantiation, in one translation unit: CGAL headers compile slowly.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  polystance_add_test(geometry_exact_test
    SOURCES exact_geometry_test.cc
    DEPS polystance::geometry CGAL::CGAL)
else()
  message(STATUS "CGAL not found: geometry_exact_test is not built")
endif()
