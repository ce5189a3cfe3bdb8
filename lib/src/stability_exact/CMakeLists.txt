# The exact (GMP rational) side of the robust polyhedra: exact projection, certified support
# values and the verifier of result files (spec/stability_exact.md). CGAL stays in these .cc files.
find_package(CGAL REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(sources)
  polystance_add_module(stability_exact SOURCES ${sources}
    DEPS polystance::stability polystance::lp_exact polystance::geometry
    PRIVATE_DEPS CGAL::CGAL)
endif()
