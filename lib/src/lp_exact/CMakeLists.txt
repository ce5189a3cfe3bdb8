# Exact (GMP rational) LP and the certified path for floating optima; CGAL stays in the .cc files.
find_package(CGAL REQUIRED)
polystance_add_module(lp_exact
  SOURCES simplex_gmpq.cc exact_lp.cc fraction_free_lu.cc basis_certifier.cc
  DEPS polystance::lp
  PRIVATE_DEPS CGAL::CGAL)
