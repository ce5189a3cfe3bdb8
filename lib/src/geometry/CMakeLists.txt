polystance_add_module(geometry
  SOURCES instantiations.cc names.cc hausdorff.cc mesh_io.cc
  DEPS Eigen3::Eigen)
