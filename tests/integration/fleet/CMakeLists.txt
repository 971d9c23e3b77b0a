# Fleet server integration tests (label integration): the real pecman-central
# process against an in-test fake world (tests/integration/fleet/fake_world),
# ROS wire compatibility of what it sends, bad input.
if(NOT TARGET pecman-central)
  return()
endif()
pecman_add_library(fleet_testing
  SOURCES fake_world.cpp
  DEPS pecman::dds pecman::msg pecman::core)

pecman_add_dds_test(fleet_goals_test
  SOURCES fleet_goals_test.cpp
  DEPS pecman::fleet_testing pecman::dds_testing
  TIMEOUT 240)
target_compile_definitions(fleet_goals_test PRIVATE PECMAN_CENTRAL_EXE="$<TARGET_FILE:pecman-central>")
add_dependencies(fleet_goals_test pecman-central)

pecman_add_dds_test(fleet_wire_compat_test
  SOURCES fleet_wire_compat_test.cpp
  DEPS pecman::fleet_testing pecman::dds_testing
  TIMEOUT 120)
target_compile_definitions(fleet_wire_compat_test PRIVATE PECMAN_CENTRAL_EXE="$<TARGET_FILE:pecman-central>")
add_dependencies(fleet_wire_compat_test pecman-central)

pecman_add_dds_test(fleet_bad_input_test
  SOURCES fleet_bad_input_test.cpp
  DEPS pecman::fleet pecman::mapping_testing pecman::dds_testing
  TIMEOUT 120)
