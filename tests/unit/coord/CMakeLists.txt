pecman_add_test(coord_test
  SOURCES king_select_test.cpp push_test.cpp flee_test.cpp
  DEPS pecman::coord)
