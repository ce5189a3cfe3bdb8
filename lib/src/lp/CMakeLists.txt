polystance_add_module(lp SOURCES simplex.cc DEPS Eigen3::Eigen)
