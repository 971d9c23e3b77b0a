# cross/: running on the robot (Raspberry Pi 5, aarch64): the sd_notify
# helper pecman-onboard links, the arm64 .deb (install rules + CPack) and
# the deployment scripts used by `./tools/pecman cross|flash`. The toolchain
# file aarch64-linux-gnu.cmake is used by the `aarch64` preset. See
# docs/CROSS.md.

# pecman::sd_notify: systemd READY/WATCHDOG notifications, no libsystemd.
pecman_add_library(sd_notify SOURCES sd_notify.cpp DEPS pecman::core)

if(PECMAN_BUILD_TESTS)
  pecman_add_test(sd_notify_test SOURCES sd_notify_test.cpp DEPS pecman::sd_notify)
  add_test(NAME cross.can_setup
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/can_setup_test.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/debian/pecman-can-setup)
  set_tests_properties(cross.can_setup PROPERTIES LABELS unit TIMEOUT 60)
endif()

# The robot package. On by default in cross builds only, so a host
# `cmake --install` never writes to /etc.
option(PECMAN_PACKAGE "Install rules and the CPack .deb for the robot" ${CMAKE_CROSSCOMPILING})
if(PECMAN_PACKAGE)
  include(${CMAKE_CURRENT_SOURCE_DIR}/packaging.cmake)
endif()
