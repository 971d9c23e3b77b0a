pecman_add_library(core
  SOURCES geometry.cpp wall_map.cpp walls_io.cpp
  DEPS pecman::infra Eigen3::Eigen)
