polystance_add_module(stability SOURCES robust_model.cc robust_lp.cc robust_polyhedron.cc prism_polyhedron.cc cwc.cc
  DEPS polystance::core polystance::lp polystance::geometry)
