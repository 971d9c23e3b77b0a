# pecman-world: the software-in-the-loop world simulator (issue 5, docs/WORLD.md).
find_package(nlohmann_json 3 REQUIRED)

# pecman::world: the pure core (config, physics, LiDAR, SLAM grid, encoder
# odometry). No DDS, sockets, threads or clocks.
pecman_add_library(world
  SOURCES yaml_reader.cpp world_config.cpp world_builder.cpp diff_drive.cpp occupancy_builder.cpp
          lidar.cpp world_sim.cpp
  DEPS pecman::sim pecman::mapping pecman::can pecman::core
  PRIVATE_DEPS pecman::infra_yaml)

# pecman::world_node: the process around it (DDS endpoints, CAN listeners,
# the fixed-rate loop, the recorder).
pecman_add_library(world_node
  SOURCES recorder.cpp publisher.cpp world_node.cpp world_loop.cpp
  DEPS pecman::world pecman::dds pecman::can_driver nlohmann_json::nlohmann_json)

add_executable(pecman-world main.cpp)
target_link_libraries(pecman-world PRIVATE pecman::world_node pecman::cli pecman::warnings)
# Under TSan, the suppressions for the uninstrumented libddsc (only reports
# with a libddsc frame; races in our code still show).
if(PECMAN_SANITIZE MATCHES "thread")
  target_sources(pecman-world PRIVATE ${PECMAN_DDS_TSAN_SUPPRESSIONS_SOURCE})
endif()

# pecman-world-probe: subscribes to a world's topics and prints rates, frames
# and QoS (debugging and the CPU measurements in docs/WORLD.md).
add_executable(pecman-world-probe probe_main.cpp)
target_link_libraries(pecman-world-probe PRIVATE pecman::dds pecman::cli pecman::warnings)

# pecman-bench-world: Google Benchmark of the per-scan work (optional).
if(PECMAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(pecman-bench-world bench_world.cpp)
    target_link_libraries(pecman-bench-world PRIVATE pecman::world benchmark::benchmark pecman::warnings)
  endif()
endif()
