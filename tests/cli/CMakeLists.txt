polystance_add_test(cli_test SOURCES cli_test.cc DEPS polystance::core)
target_compile_definitions(cli_test PRIVATE POLYSTANCE_CLI="$<TARGET_FILE:polystance>")
add_dependencies(cli_test polystance)
