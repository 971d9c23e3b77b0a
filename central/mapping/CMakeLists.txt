# Map ingest: ROS map_server maps -> occupancy grids -> wall segments -> deltas.
# Links core, OpenCV and infra_yaml (libyaml); never DDS (see docs/MAPPING.md).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ximgproc)

pecman_add_library(mapping
  SOURCES map_yaml.cpp map_image.cpp pnm_decode.cpp map_loader.cpp
          wall_cells.cpp polyline.cpp grid_walls.cpp wall_diff.cpp wall_ingest.cpp
          map_walls.cpp
  DEPS pecman::core
  PRIVATE_DEPS pecman::infra_yaml opencv_core opencv_imgproc opencv_imgcodecs opencv_ximgproc)

# Synthetic grids for tests and benchmarks (test-only; no OpenCV).
pecman_add_library(mapping_testing
  SOURCES testing/synthetic_grid.cpp
  DEPS pecman::core)

# pecman-map2walls: map_server map -> walls file (+ preview PNG). The CLI
# parser lives in tools/sim (pecman::cli), which exists whenever tools build.
if(PECMAN_BUILD_TOOLS)
  pecman_add_library(map2walls
    SOURCES tools/map2walls.cpp tools/preview.cpp
    DEPS pecman::mapping pecman::cli
    PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
  add_executable(pecman-map2walls tools/map2walls_main.cpp)
  target_link_libraries(pecman-map2walls PRIVATE pecman::map2walls pecman::warnings)
endif()

# pecman-bench-mapping: Google Benchmark, only when asked for and available.
if(PECMAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(pecman-bench-mapping bench/bench_mapping.cpp)
    target_link_libraries(pecman-bench-mapping PRIVATE pecman::mapping pecman::mapping_testing
                          benchmark::benchmark pecman::warnings)
    target_compile_definitions(pecman-bench-mapping PRIVATE PECMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  else()
    message(STATUS "pecman-bench-mapping: Google Benchmark not found, not built")
  endif()
endif()
