pecman_add_test(planner_test
  SOURCES tree_test.cpp grow_test.cpp static_repair_test.cpp morph_test.cpp params_test.cpp
  DEPS pecman::planner)
