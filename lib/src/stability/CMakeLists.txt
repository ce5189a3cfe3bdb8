polystance_add_module(stability SOURCES robust_model.cc robust_lp.cc DEPS polystance::core polystance::lp)
