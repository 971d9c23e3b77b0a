cmake_minimum_required(VERSION 3.25)
project(pecman VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Perception-enabled collaborative multi-agent navigation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# What to build. The onboard-only (cross) build turns the central server,
# the simulator and the benchmarks off; see cross/ and CMakePresets.json.
option(PECMAN_BUILD_CENTRAL "Build the central server and its libraries" ON)
option(PECMAN_BUILD_TOOLS "Build the simulator, benchmarks and tools" ON)
option(PECMAN_BUILD_ONBOARD_TOOLS
       "Build tools/motor-sim even with PECMAN_BUILD_TOOLS=OFF (aarch64 preset, for HIL)" OFF)
option(PECMAN_BUILD_TESTS "Build the test suite" ON)
option(PECMAN_BUILD_BENCH "Build the Google Benchmark suite (needs OMPL)" ON)
if(DEFINED ENV{CI})
  set(_werror_default ON)
else()
  set(_werror_default OFF)
endif()
option(PECMAN_WERROR "Treat compiler warnings as errors (ON in CI)" ${_werror_default})
set(PECMAN_SANITIZE "" CACHE STRING "Sanitizers: '', 'address;undefined' or 'thread'")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PecmanWarnings)
include(PecmanHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(PECMAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(shared)
if(PECMAN_BUILD_CENTRAL)
  add_subdirectory(central)
endif()
add_subdirectory(onboard)
if(PECMAN_BUILD_TOOLS)
  add_subdirectory(tools)
elseif(PECMAN_BUILD_ONBOARD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/motor-sim/CMakeLists.txt)
  # motor-sim needs, besides shared/ and onboard/, only the CLI parser that
  # tools/sim defines (pecman::cli), not the simulator itself.
  pecman_add_library(cli SOURCES tools/sim/cli_args.cpp DEPS pecman::core)
  add_subdirectory(tools/motor-sim)
endif()
if(PECMAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# Robot-side support (sd_notify, the arm64 .deb): last, so its install rules
# see every target. See cross/CMakeLists.txt.
add_subdirectory(cross)
