# onboard/app: the pecman-onboard executable (config loader, threads, DDS
# adapters) and pecman-onboard-probe, its test driver (integration and HIL
# tests, latency measurements; never packaged). See docs/ONBOARD.md.
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Everything but main(): unit-testable glue.
pecman_add_library(onboard_app
  SOURCES yaml_section.cpp config.cpp grid_walls.cpp convert.cpp log.cpp stats.cpp
          channels.cpp control_loop.cpp dds_node.cpp perception_node.cpp app.cpp cli.cpp
  DEPS pecman::onboard_core pecman::can_driver pecman::perception pecman::dds pecman::sd_notify
       Threads::Threads
  PRIVATE_DEPS yaml-cpp)

add_executable(pecman-onboard main.cpp)
target_link_libraries(pecman-onboard PRIVATE pecman::onboard_app pecman::warnings)
target_compile_definitions(pecman-onboard PRIVATE PECMAN_VERSION="${PROJECT_VERSION}")
