polystance_add_test(core_model_test SOURCES model_test.cc DEPS polystance::core)
polystance_add_test(core_json_schema_test SOURCES json_schema_test.cc DEPS polystance::core)
polystance_add_test(core_scenario_io_test SOURCES scenario_io_test.cc DEPS polystance::core)
