# Shared build rules: warnings, sanitizers, and one-line helpers for modules, tests, fuzzers.

set(POLYSTANCE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
    -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports bogus -Wrestrict on std::string concatenation (GCC PR 105329).
  list(APPEND POLYSTANCE_WARNINGS -Wno-restrict)
endif()

if(POLYSTANCE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# The modules that exist, in dependency order; polystance::all links every one of them.
set_property(GLOBAL PROPERTY POLYSTANCE_MODULES "")

# polystance_add_module(NAME SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
#   defines target polystance_<NAME> with alias polystance::<NAME>; public headers live in
#   lib/include/polystance/<NAME>/, sources in lib/src/<NAME>/.
function(polystance_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(polystance_${name} ${ARG_SOURCES})
  add_library(polystance::${name} ALIAS polystance_${name})
  target_include_directories(polystance_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
  target_compile_features(polystance_${name} PUBLIC cxx_std_20)
  target_compile_options(polystance_${name} PRIVATE ${POLYSTANCE_WARNINGS})
  target_link_libraries(polystance_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(polystance_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  set_property(GLOBAL APPEND PROPERTY POLYSTANCE_MODULES polystance_${name})
endfunction()

# polystance_add_test(NAME SOURCES ... [DEPS ...] [LABELS ...])
#   a GoogleTest executable; each TEST becomes its own ctest entry, labelled (default: unit).
function(polystance_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${POLYSTANCE_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    POLYSTANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" POLYSTANCE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()
