# Narrow-corridor coordination (PECMAN Phase 4): the Global King layer.
# Pure: links core only (no DDS, no threads, no OpenCV); see docs/COORDINATION.md.
pecman_add_library(coord
  SOURCES params.cpp geometry_util.cpp coordinator.cpp push.cpp flee.cpp standoff.cpp
  DEPS pecman::core)

# pecman-bench-coord: Google Benchmark of one coordinator step, when available.
if(PECMAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(pecman-bench-coord bench/bench_coord.cpp)
    target_link_libraries(pecman-bench-coord PRIVATE pecman::coord benchmark::benchmark
                          pecman::warnings)
  else()
    message(STATUS "pecman-bench-coord: Google Benchmark not found, not built")
  endif()
endif()
