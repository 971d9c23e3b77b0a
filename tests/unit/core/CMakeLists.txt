pecman_add_test(core_test
  SOURCES geometry_test.cpp wall_map_test.cpp walls_io_test.cpp rng_test.cpp progress_watch_test.cpp
  DEPS pecman::core)
