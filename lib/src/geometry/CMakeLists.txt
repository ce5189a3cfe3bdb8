polystance_add_module(geometry
  SOURCES instantiations.cc names.cc
  DEPS Eigen3::Eigen)
