# pecman-world integration tests (label integration): the world runs as a
# separate process on this test process's private DDS domain (loopback), next
# to pecman-motor-sim on a unix CAN bus for drive: can.
find_package(nlohmann_json 3 REQUIRED)
add_library(pecman_world_test_support STATIC world_test_support.cpp)
target_link_libraries(pecman_world_test_support PUBLIC pecman::dds_testing pecman::test_process PRIVATE pecman::warnings)

pecman_add_dds_test(world_cmd_vel_test
  SOURCES world_cmd_vel_test.cpp
  DEPS pecman_world_test_support pecman::msg nlohmann_json::nlohmann_json
  TIMEOUT 120)
target_compile_definitions(world_cmd_vel_test PRIVATE PECMAN_WORLD_BIN="$<TARGET_FILE:pecman-world>")
add_dependencies(world_cmd_vel_test pecman-world)

pecman_add_dds_test(world_can_test
  SOURCES world_can_test.cpp
  DEPS pecman_world_test_support pecman::msg pecman::can_driver nlohmann_json::nlohmann_json
  TIMEOUT 120)
target_compile_definitions(world_can_test PRIVATE PECMAN_WORLD_BIN="$<TARGET_FILE:pecman-world>"
                           PECMAN_MOTOR_SIM_BIN="$<TARGET_FILE:pecman-motor-sim>")
add_dependencies(world_can_test pecman-world pecman-motor-sim)
