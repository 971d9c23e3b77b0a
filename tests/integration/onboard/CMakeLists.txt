# pecman-onboard as a process on a unix CAN bus with pecman-motor-sim, driven
# by the in-process probe (onboard/app/probe) over loopback DDS. Label:
# integration (pecman_add_dds_test sets the loopback CYCLONEDDS_URI).
if(TARGET pecman-onboard AND TARGET pecman-motor-sim)
  pecman_add_dds_test(onboard_integration_test
    SOURCES onboard_integration_test.cpp
    DEPS pecman::onboard_probe pecman::dds_testing pecman::test_process
    TIMEOUT 120)
  target_compile_definitions(onboard_integration_test PRIVATE
    PECMAN_ONBOARD_BIN="$<TARGET_FILE:pecman-onboard>"
    PECMAN_MOTOR_SIM_BIN="$<TARGET_FILE:pecman-motor-sim>")
  add_dependencies(onboard_integration_test pecman-onboard pecman-motor-sim)
endif()
