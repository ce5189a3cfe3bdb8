# The exact-cone oracle: Ceres stays private (no Ceres header in the public API).
find_package(Ceres REQUIRED)
polystance_add_module(cone_oracle SOURCES exact_cone_oracle.cc
  DEPS polystance::stability
  PRIVATE_DEPS Ceres::ceres)
