# The corridor stress test (issue 4): ORCA baseline, the CorridorLayer
# adapters (King, ORCA) and the corridor scenario.
pecman_add_library(corridor
  SOURCES orca_lp.cpp orca.cpp king_layer.cpp orca_layer.cpp corridor_scenario.cpp
  DEPS pecman::coord pecman::core)
