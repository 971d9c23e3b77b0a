# Narrow-corridor coordination (PECMAN Phase 4): the Global King layer.
# Pure: links core only (no DDS, no threads, no OpenCV); see docs/COORDINATION.md.
pecman_add_library(coord
  SOURCES params.cpp geometry_util.cpp coordinator.cpp push.cpp flee.cpp
  DEPS pecman::core)
