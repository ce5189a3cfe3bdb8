# The QP module: problem, QPS reader, sparse interior point (SuiteSparse AMD + LDL), dense active set.
find_path(POLYSTANCE_SUITESPARSE_INCLUDE_DIR ldl.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(POLYSTANCE_LDL_LIBRARY ldl REQUIRED)
find_library(POLYSTANCE_AMD_LIBRARY amd REQUIRED)
find_library(POLYSTANCE_SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

polystance_add_module(qp
  SOURCES qp_problem.cc qp_residuals.cc qps_reader.cc kkt_ldl.cc ipm_solver.cc active_set_solver.cc
  DEPS Eigen3::Eigen
  PRIVATE_DEPS ${POLYSTANCE_LDL_LIBRARY} ${POLYSTANCE_AMD_LIBRARY} ${POLYSTANCE_SUITESPARSECONFIG_LIBRARY})
target_include_directories(polystance_qp SYSTEM PRIVATE ${POLYSTANCE_SUITESPARSE_INCLUDE_DIR})
