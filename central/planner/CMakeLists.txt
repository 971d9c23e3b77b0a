pecman_add_library(planner
  SOURCES params.cpp tree.cpp planner.cpp path.cpp repair.cpp morph.cpp improve.cpp invariants.cpp
  DEPS pecman::core)
