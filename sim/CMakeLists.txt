# The ODE simulation and scenario oracle: its own targets, never linked by lib/ (DESIGN.md §1, §6).
# ODE must be the double-precision build (Debian's libode-dev is): checked here so a single-
# precision ODE fails at configure time, not as silently wrong physics.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_INCLUDES ${ODE_INCLUDE_DIRS})
check_cxx_source_compiles("#include <ode/ode.h>
#ifndef dDOUBLE
#error ODE is not built in double precision
#endif
int main() { return 0; }" POLYSTANCE_ODE_IS_DOUBLE)
if(NOT POLYSTANCE_ODE_IS_DOUBLE)
  message(FATAL_ERROR "polystance needs ODE built with double precision (dDOUBLE)")
endif()
