# DDS integration tests: loopback only (CYCLONEDDS_URI set per test by
# pecman_add_dds_test), one domain id per test process (pecman::dds_testing).
add_library(pecman_msg_test_cases STATIC message_cases.cpp)
target_link_libraries(pecman_msg_test_cases PUBLIC pecman::dds GTest::gtest PRIVATE pecman::warnings)

add_executable(dds_echo_peer dds_echo_peer.cpp ${PECMAN_DDS_TSAN_SUPPRESSIONS_SOURCE})
target_link_libraries(dds_echo_peer PRIVATE pecman::dds pecman::warnings)
set_target_properties(dds_echo_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

pecman_add_dds_test(dds_inprocess_test
  SOURCES dds_inprocess_test.cpp
  DEPS pecman_msg_test_cases pecman::dds_testing)
pecman_add_dds_test(dds_two_process_test
  SOURCES dds_two_process_test.cpp
  DEPS pecman_msg_test_cases pecman::dds_testing pecman::test_process)
target_compile_definitions(dds_two_process_test PRIVATE PECMAN_DDS_ECHO_PEER="$<TARGET_FILE:dds_echo_peer>")
add_dependencies(dds_two_process_test dds_echo_peer)
pecman_add_dds_test(dds_wire_compat_test
  SOURCES wire_compat_test.cpp
  DEPS pecman_msg_test_cases pecman::dds_testing)
