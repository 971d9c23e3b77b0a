# Fleet server unit tests (label unit). The shutdown test runs the real
# pecman-central (DDS on loopback, its own domain id) and is quick.
if(NOT TARGET pecman_fleet_core)
  return()  # PECMAN_BUILD_CENTRAL=OFF
endif()
pecman_add_test(fleet_test
  SOURCES config_test.cpp config_input_test.cpp delta_log_test.cpp frames_test.cpp ingest_test.cpp robot_planner_test.cpp
          goal_state_test.cpp
  DEPS pecman::fleet_core pecman::mapping_testing)

if(TARGET pecman-central AND COMMAND pecman_add_dds_test)
  pecman_add_dds_test(fleet_shutdown_test
    SOURCES shutdown_test.cpp
    DEPS pecman::dds_testing
    LABELS unit)
  target_compile_definitions(fleet_shutdown_test PRIVATE PECMAN_CENTRAL_EXE="$<TARGET_FILE:pecman-central>")
  add_dependencies(fleet_shutdown_test pecman-central)
endif()
