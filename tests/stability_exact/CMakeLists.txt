# One executable per *_test.cc (exact polyhedra, verifier); CGAL only where a test needs it.
file(GLOB exact_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${exact_tests})
  get_filename_component(stem ${source} NAME_WE)
  polystance_add_test(${stem} SOURCES ${source} DEPS polystance::all)
endforeach()
