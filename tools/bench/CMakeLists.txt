# pecman-bench: the Google Benchmark suite (docs/BENCHMARKS.md). OMPL is a
# bench-only dependency: the peer measured side by side in the same run.
if(NOT PECMAN_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)
find_package(ompl REQUIRED)

add_executable(pecman-bench planner_bench.cpp ompl_bench.cpp)
target_include_directories(pecman-bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(pecman-bench PRIVATE pecman::planner benchmark::benchmark_main
                      ${OMPL_LIBRARIES} pecman::warnings)
target_compile_definitions(pecman-bench PRIVATE PECMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# OMPL headers trip some of our warnings; they are not our code.
set_source_files_properties(ompl_bench.cpp PROPERTIES COMPILE_OPTIONS "-Wno-old-style-cast;-Wno-shadow;-Wno-conversion;-Wno-null-dereference;-Wno-overloaded-virtual")
