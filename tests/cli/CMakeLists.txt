# One executable per *_test.cc: each runs the built `polystance` binary (testing/cli_runner.h).
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${cli_tests})
  get_filename_component(stem ${source} NAME_WE)
  polystance_add_test(${stem} SOURCES ${source} DEPS polystance::core)
  target_compile_definitions(${stem} PRIVATE POLYSTANCE_CLI="$<TARGET_FILE:polystance>")
  add_dependencies(${stem} polystance)
endforeach()
