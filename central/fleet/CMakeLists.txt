# The fleet server (issue 5): pecman::fleet_core (config, delta log, frames,
# ingest, the per-robot planning cycle, logger: no DDS, starts no threads),
# pecman::fleet (the threaded DDS server) and the pecman-central executable.
# See docs/CENTRAL.md.
find_package(Threads REQUIRED)

pecman_add_library(fleet_core
  SOURCES log.cpp yaml_reader.cpp config.cpp delta_log.cpp fleet_state.cpp fleet_ingest.cpp robot_planner.cpp
          goal_state.cpp
  DEPS pecman::planner pecman::coord pecman::mapping pecman::core
  PRIVATE_DEPS pecman::infra_yaml)

pecman_add_library(fleet
  SOURCES server.cpp server_rx.cpp server_plan.cpp
  DEPS pecman::fleet_core pecman::dds pecman::msg Threads::Threads)

add_executable(pecman-central main.cpp)
target_link_libraries(pecman-central PRIVATE pecman::fleet pecman::warnings)
# Under TSan, the suppressions for the uninstrumented libddsc (only reports
# with a libddsc frame; races in our code still show).
if(PECMAN_SANITIZE MATCHES "thread")
  target_sources(pecman-central PRIVATE ${PECMAN_DDS_TSAN_SUPPRESSIONS_SOURCE})
endif()

# pecman-bench-fleet: delta log vs moodycamel::ConcurrentQueue, the 16-robot
# Hospital scaling run, grid -> walls on 4000x4000 (tools/bench/fleet_*.cpp).
if(PECMAN_BUILD_BENCH AND PECMAN_BUILD_TOOLS)
  find_package(benchmark QUIET)
  # Debian libconcurrentqueue-dev: /usr/include/concurrentqueue/concurrentqueue.h
  find_path(PECMAN_CONCURRENTQUEUE_DIR concurrentqueue/concurrentqueue.h)
  if(benchmark_FOUND AND PECMAN_CONCURRENTQUEUE_DIR AND EXISTS ${PROJECT_SOURCE_DIR}/tools/bench/fleet_bench.cpp)
    add_executable(pecman-bench-fleet ${PROJECT_SOURCE_DIR}/tools/bench/fleet_bench.cpp
                   ${PROJECT_SOURCE_DIR}/tools/bench/fleet_scaling.cpp)
    target_include_directories(pecman-bench-fleet SYSTEM PRIVATE ${PECMAN_CONCURRENTQUEUE_DIR})
    target_link_libraries(pecman-bench-fleet PRIVATE pecman::fleet_core pecman::sim pecman::mapping_testing
                          benchmark::benchmark pecman::warnings)
    target_compile_definitions(pecman-bench-fleet PRIVATE PECMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # moodycamel's header trips GCC's flow-based null-dereference warning when inlined.
    set_source_files_properties(${PROJECT_SOURCE_DIR}/tools/bench/fleet_bench.cpp
                                PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference")
  else()
    message(STATUS "pecman-bench-fleet: Google Benchmark or libconcurrentqueue-dev missing, not built")
  endif()
endif()
