# onboard/app: the pecman-onboard executable (config loader, threads, DDS
# adapters) and pecman-onboard-probe, its test driver (integration and HIL
# tests, latency measurements; never packaged). See docs/ONBOARD.md.
find_package(Threads REQUIRED)

# Everything but main(): unit-testable glue.
pecman_add_library(onboard_app
  SOURCES yaml_section.cpp config.cpp grid_walls.cpp convert.cpp log.cpp stats.cpp
          channels.cpp control_loop.cpp dds_node.cpp perception_node.cpp app.cpp cli.cpp heap.cpp
  DEPS pecman::onboard_core pecman::can_driver pecman::perception pecman::dds pecman::sd_notify
       Threads::Threads
  PRIVATE_DEPS pecman::infra_yaml)

add_executable(pecman-onboard main.cpp)
target_link_libraries(pecman-onboard PRIVATE pecman::onboard_app pecman::warnings)
target_compile_definitions(pecman-onboard PRIVATE PECMAN_VERSION="${PROJECT_VERSION}")

# The test driver (DDS participant + CAN listener playing the rest of the
# system); built for aarch64 too so the HIL VM can run it. Not packaged.
pecman_add_library(onboard_probe
  SOURCES probe/probe_world.cpp probe/probe_core.cpp probe/probe.cpp probe/probe_stops.cpp
  DEPS pecman::onboard_app)
add_executable(pecman-onboard-probe probe/probe_main.cpp)
target_link_libraries(pecman-onboard-probe PRIVATE pecman::onboard_probe pecman::warnings)

# Microbenchmarks (Google Benchmark, libbenchmark-dev): host builds only.
if(PECMAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(pecman-bench-onboard bench_onboard.cpp)
    target_link_libraries(pecman-bench-onboard PRIVATE pecman::onboard_app benchmark::benchmark
                          pecman::warnings)
  endif()
endif()
