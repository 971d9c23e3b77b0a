# Reliability: DDS Security and fault injection (docs/RELIABILITY.md).
# Label integration. Certificates come from ./tools/pecman pki into this
# build directory (pki/, and pki-rogue/ as a look-alike fleet with its own CAs).
if(TARGET pecman::dds AND TARGET pecman::dds_testing)
  add_executable(pecman-security-peer security_peer.cpp)
  target_link_libraries(pecman-security-peer PRIVATE pecman::dds pecman::warnings)
  set_target_properties(pecman-security-peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

  pecman_add_dds_test(security_dds_test
    SOURCES security_dds_test.cpp
    DEPS pecman::dds pecman::dds_testing pecman::test_process
    TIMEOUT 120)
  target_compile_definitions(security_dds_test PRIVATE
    PECMAN_SECURITY_PEER_BIN="$<TARGET_FILE:pecman-security-peer>"
    PECMAN_FAULTS_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(security_dds_test pecman-security-peer)

  if(TARGET pecman-onboard AND TARGET pecman-motor-sim AND TARGET pecman::onboard_probe)
    pecman_add_dds_test(onboard_faults_test
      SOURCES onboard_faults_test.cpp
      DEPS pecman::onboard_probe pecman::dds_testing pecman::test_process
      TIMEOUT 120)
    target_compile_definitions(onboard_faults_test PRIVATE
      PECMAN_ONBOARD_BIN="$<TARGET_FILE:pecman-onboard>"
      PECMAN_MOTOR_SIM_BIN="$<TARGET_FILE:pecman-motor-sim>"
      PECMAN_FAULTS_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
    add_dependencies(onboard_faults_test pecman-onboard pecman-motor-sim)
  endif()
endif()

# Simulator fault injection (tools/sim/faults.hpp, pecman-sim run --drop-rate ...).
if(TARGET pecman::sim_app)
  pecman_add_test(sim_faults_test
    SOURCES sim_faults_test.cpp
    DEPS pecman::sim_app
    LABELS integration
    TIMEOUT 600)
  pecman_add_test(fault_options_test
    SOURCES fault_options_test.cpp
    DEPS pecman::sim_app)
endif()
