find_package(Threads REQUIRED)
pecman_add_test(onboard_core_test
  SOURCES velocity_limiter_test.cpp path_follower_test.cpp clearance_guard_test.cpp estop_supervisor_test.cpp
          stop_zone_test.cpp motor_link_test.cpp control_core_test.cpp spsc_ring_test.cpp
          external_estop_test.cpp zone_stop_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/unit/perception/alloc_counter.cpp
  DEPS pecman::onboard_core Threads::Threads)
pecman_add_test(can_driver_test
  SOURCES unix_bus_test.cpp can_rx_loop_test.cpp
  DEPS pecman::can_driver Threads::Threads)
pecman_add_test(motor_sim_test
  SOURCES motor_sim_test.cpp onboard_sil_test.cpp
  DEPS pecman::motor_sim pecman::onboard_core)
# pecman-onboard glue (onboard/app): config/CLI, grid walls, conversions,
# mailbox, the control loop against an in-memory bus.
pecman_add_test(onboard_app_test
  SOURCES app_config_test.cpp app_config_input_test.cpp app_grid_walls_test.cpp app_convert_test.cpp
          app_control_loop_test.cpp app_control_loop_stops_test.cpp app_reject_counter_test.cpp
          app_heap_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/unit/perception/alloc_counter.cpp
  DEPS pecman::onboard_app Threads::Threads)
