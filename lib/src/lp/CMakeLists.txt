polystance_add_module(lp SOURCES simplex.cc simplex_long_double.cc DEPS Eigen3::Eigen)
