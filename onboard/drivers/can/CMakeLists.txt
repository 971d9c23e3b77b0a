# pecman::can_driver: SocketCAN and the Unix-datagram virtual bus.
pecman_add_library(can_driver
  SOURCES can_bus.cpp socketcan_bus.cpp unix_bus.cpp can_rx_loop.cpp
  DEPS pecman::can pecman::core pecman::onboard_core)

# Standalone SocketCAN check for a host/VM with vcan. Built, not registered
# with ctest (this CI host's kernel has no CAN); the HIL suite runs it.
add_executable(pecman-cantest cantest.cpp)
target_link_libraries(pecman-cantest PRIVATE pecman::can_driver pecman::warnings)
