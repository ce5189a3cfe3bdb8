# The polystance command line: one cmd_<name>.cc per subcommand, each registering itself.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/polystance/cmd_*.cc)
add_executable(polystance polystance/main.cc polystance/cli_common.cc polystance/svg_plot.cc ${command_sources})
target_compile_options(polystance PRIVATE ${POLYSTANCE_WARNINGS})
target_compile_definitions(polystance PRIVATE POLYSTANCE_VERSION="${PROJECT_VERSION}")
target_link_libraries(polystance PRIVATE polystance::all CLI11::CLI11)
install(TARGETS polystance RUNTIME DESTINATION bin)
