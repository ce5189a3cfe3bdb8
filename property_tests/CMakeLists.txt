# rapidcheck properties through GoogleTest, one <module>_prop.cc each (label property).
# RC_PARAMS (e.g. "seed=42 max_success=1000") sets the seed and the number of cases; ci/ pins it.
file(GLOB prop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_prop.cc)
foreach(source ${prop_sources})
  get_filename_component(stem ${source} NAME_WE)
  polystance_add_test(${stem} SOURCES ${source} DEPS polystance::all rapidcheck rapidcheck_gtest LABELS property)
endforeach()
