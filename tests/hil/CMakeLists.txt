# Tests of the robot-side deliverables, run from the host build:
#   cross.*   the aarch64 build (./tools/pecman cross into build/aarch64) and its .deb
#   deploy.*  ./tools/pecman flash into a directory root and over SSH (local sshd)
#   hil.*     scenarios on a virtual CAN bus in a QEMU arm64 VM (tests/hil/hil.sh)
# Fixtures: cross_build (the aarch64 build + package), hil_image (kernel,
# initramfs, guest programs). See docs/CROSS.md and docs/HIL.md.
set(_hil ${CMAKE_CURRENT_SOURCE_DIR})
set(_aarch64 ${PROJECT_SOURCE_DIR}/build/aarch64)

add_test(NAME cross.build COMMAND ${PROJECT_SOURCE_DIR}/tools/pecman cross)
set_tests_properties(cross.build PROPERTIES LABELS cross TIMEOUT 2400 FIXTURES_SETUP cross_build)

# OpenCV must never reach the robot binaries (direct or indirect NEEDED).
set(_require "")
if(TARGET pecman-onboard)
  set(_require --require pecman-onboard)
endif()
add_test(NAME cross.no_opencv
         COMMAND bash ${_hil}/cross_checks.sh no-opencv ${_aarch64} ${_require})
set_tests_properties(cross.no_opencv PROPERTIES LABELS cross TIMEOUT 120
                     FIXTURES_REQUIRED cross_build SKIP_RETURN_CODE 77)
# ...and the check does catch it: a host program linking opencv_core.
find_package(OpenCV QUIET COMPONENTS core)
if(OpenCV_FOUND)
  add_executable(pecman-hil-opencv-probe probes/opencv_probe.cpp)
  target_link_libraries(pecman-hil-opencv-probe PRIVATE opencv_core pecman::warnings)
  add_executable(pecman-hil-plain-probe probes/plain_probe.cpp)
  target_link_libraries(pecman-hil-plain-probe PRIVATE pecman::warnings)
  set_target_properties(pecman-hil-opencv-probe pecman-hil-plain-probe PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME cross.no_opencv_detects
           COMMAND bash ${_hil}/cross_checks.sh no-opencv-selftest
                   $<TARGET_FILE:pecman-hil-opencv-probe> $<TARGET_FILE:pecman-hil-plain-probe>)
  set_tests_properties(cross.no_opencv_detects PROPERTIES LABELS "cross;unit" TIMEOUT 60)
endif()
add_test(NAME cross.deb COMMAND bash ${_hil}/cross_checks.sh deb ${_aarch64})
set_tests_properties(cross.deb PROPERTIES LABELS cross TIMEOUT 120 FIXTURES_REQUIRED cross_build)

add_test(NAME deploy.root
         COMMAND bash ${_hil}/deploy_root_test.sh ${_aarch64} ${CMAKE_CURRENT_BINARY_DIR}/deploy-root)
set_tests_properties(deploy.root PROPERTIES LABELS "deploy;integration" TIMEOUT 300
                     FIXTURES_REQUIRED cross_build)
add_test(NAME deploy.ssh
         COMMAND bash ${_hil}/deploy_ssh_test.sh ${_aarch64} ${CMAKE_CURRENT_BINARY_DIR}/deploy-ssh)
set_tests_properties(deploy.ssh PROPERTIES LABELS "deploy;integration" TIMEOUT 300
                     FIXTURES_REQUIRED cross_build SKIP_RETURN_CODE 77)

# --- HIL scenarios ----------------------------------------------------------
add_test(NAME hil.setup COMMAND ${_hil}/hil.sh setup)
set_tests_properties(hil.setup PROPERTIES LABELS hil TIMEOUT 900 FIXTURES_SETUP hil_image)

# pecman_hil_scenario(<name> [CROSS] [TIMEOUT s] [EXPECT_RC rc])
#   ctest hil.<name> runs tests/hil/scenarios/<name>.sh (see hil.sh and
#   docs/HIL.md); CROSS = it needs binaries of the aarch64 build. Artifacts
#   and the console log land in <build>/hil/<name>/. EXPECT_RC: the harness
#   must report exactly this exit code (harness self-tests).
function(pecman_hil_scenario name)
  cmake_parse_arguments(A "CROSS" "TIMEOUT;EXPECT_RC" "" ${ARGN})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  math(EXPR _inner "${A_TIMEOUT} - 30")
  set(_fixtures hil_image)
  if(A_CROSS)
    list(APPEND _fixtures cross_build)
  endif()
  set(_cmd ${_hil}/hil.sh run ${name} --out ${PROJECT_BINARY_DIR}/hil/${name}
           --native-bin-dir ${PROJECT_BINARY_DIR}/bin --timeout ${_inner})
  if(DEFINED A_EXPECT_RC)
    set(_cmd bash ${_hil}/expect_rc.sh ${A_EXPECT_RC} ${_cmd})
  endif()
  add_test(NAME hil.${name} COMMAND ${_cmd})
  set_tests_properties(hil.${name} PROPERTIES LABELS hil TIMEOUT ${A_TIMEOUT}
                       FIXTURES_REQUIRED "${_fixtures}")
endfunction()

pecman_hil_scenario(can_utils)
pecman_hil_scenario(candump_replay)
pecman_hil_scenario(vcan_pingpong)
pecman_hil_scenario(selftest_fail EXPECT_RC 7)
if(TARGET pecman-cantest)
  pecman_hil_scenario(pecman_cantest CROSS)
endif()
pecman_hil_scenario(dds_loopback CROSS)  # CROSS: needs cyclonedds-dev:arm64
if(TARGET pecman-motor-sim AND TARGET pecman-canutil)
  pecman_hil_scenario(motor_sim_heartbeat CROSS)
endif()
# pecman-onboard (onboard/app) with pecman-motor-sim and its test driver
# pecman-onboard-probe in the VM (docs/ONBOARD.md).
if(TARGET pecman-onboard AND TARGET pecman-onboard-probe AND TARGET pecman-motor-sim)
  pecman_hil_scenario(onboard_drive CROSS TIMEOUT 600)
  pecman_hil_scenario(onboard_estop CROSS TIMEOUT 900)
  pecman_hil_scenario(onboard_bus_down CROSS TIMEOUT 600)
  pecman_hil_scenario(onboard_motor_fault CROSS TIMEOUT 600)
  pecman_hil_scenario(onboard_odrive CROSS TIMEOUT 600)
endif()
