# Guest-side test programs of the HIL harness (tests/hil/hil.sh builds this
# as its own small project: for aarch64 with cross/aarch64-linux-gnu.cmake
# into build/hil-guest-aarch64, or for the host into build/hil-guest-host).
# pecman-hil-vcan needs only libc/libstdc++ and SocketCAN headers.
cmake_minimum_required(VERSION 3.25)
project(pecman_hil_guest LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
option(PECMAN_WERROR "Treat compiler warnings as errors" ON)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../../cmake/PecmanWarnings.cmake)

add_executable(pecman-hil-vcan vcan_pingpong.cpp)
target_link_libraries(pecman-hil-vcan PRIVATE pecman::warnings)

# DDS discovery over the guest's loopback; needs the target's Cyclone DDS
# (cyclonedds-dev:arm64, installed by `./tools/pecman cross`).
find_package(CycloneDDS 0.10 QUIET)
if(CycloneDDS_FOUND)
  add_executable(pecman-hil-dds dds_discovery.cpp)
  target_link_libraries(pecman-hil-dds PRIVATE CycloneDDS::ddsc pecman::warnings)
endif()
