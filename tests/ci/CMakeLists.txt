polystance_add_test(ci_scripts_test SOURCES ci_scripts_test.cc)
target_compile_definitions(ci_scripts_test PRIVATE POLYSTANCE_PYTHON="${Python3_EXECUTABLE}")
