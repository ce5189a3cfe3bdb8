polystance_add_test(stability_robust_test SOURCES robust_test.cc DEPS polystance::stability)
polystance_add_test(stability_robust_cli_test SOURCES robust_cli_test.cc DEPS polystance::stability)
target_compile_definitions(stability_robust_cli_test PRIVATE POLYSTANCE_CLI="$<TARGET_FILE:polystance>")
add_dependencies(stability_robust_cli_test polystance)
