# pecman::perception: residual-point clustering and tracking (pure, core only).
pecman_add_library(perception
  SOURCES residual_tracker.cpp scan_log.cpp
  DEPS pecman::core)
