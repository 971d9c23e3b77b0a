# Message layer: ROS 2 Humble wire types generated from IDL by Cyclone's idlc
# (pecman::msg, plus pure conversions to the core types), the thin C++ DDS
# wrapper (pecman::dds) and a test helper (pecman::dds_testing). See docs/DDS.md.
find_package(CycloneDDS 0.10 REQUIRED)

# The idlc that generates the C code runs on the BUILD host. For a cross build
# point PECMAN_IDLC at the host's /usr/bin/idlc (the default search ignores the
# cross sysroot). Its version must equal the target's libddsc version: the
# generated descriptors are tied to the ddsc release.
find_program(PECMAN_IDLC idlc NO_CMAKE_FIND_ROOT_PATH
             DOC "host idlc (cyclonedds-tools) used to generate C from shared/msg/idl")
if(NOT PECMAN_IDLC)
  message(FATAL_ERROR "idlc not found: install cyclonedds-tools or set -DPECMAN_IDLC=/path/to/idlc")
endif()
execute_process(COMMAND ${PECMAN_IDLC} -v OUTPUT_VARIABLE _idlc_version_out
                RESULT_VARIABLE _idlc_rc ERROR_QUIET)
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" _idlc_version "${_idlc_version_out}")
if(NOT _idlc_rc EQUAL 0 OR NOT _idlc_version VERSION_EQUAL CycloneDDS_VERSION)
  message(FATAL_ERROR "PECMAN_IDLC=${PECMAN_IDLC} reports '${_idlc_version}' but CycloneDDS is "
                      "${CycloneDDS_VERSION}; they must match")
endif()

# IDL -> C. Output goes to <build>/generated/shared/msg/idl/<name>.{c,h}, so
# code includes "shared/msg/idl/nav_msgs.h" (pecman_add_library already puts
# <build>/generated on the include path) and the generated headers find each
# other as siblings.
set(PECMAN_IDL_FILES
  builtin_interfaces std_msgs geometry_msgs nav_msgs sensor_msgs tf2_msgs
  visualization_msgs rmw_dds_common pecman_msgs)
set(_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/idl)
set(_gen_dir ${PROJECT_BINARY_DIR}/generated/shared/msg/idl)
set(_idl_all "")
foreach(_name ${PECMAN_IDL_FILES})
  list(APPEND _idl_all ${_idl_dir}/${_name}.idl)
endforeach()
set(_gen_sources "")
foreach(_name ${PECMAN_IDL_FILES})
  add_custom_command(
    OUTPUT ${_gen_dir}/${_name}.c ${_gen_dir}/${_name}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}
    COMMAND ${PECMAN_IDLC} -x final -I ${_idl_dir} -o ${_gen_dir} ${_idl_dir}/${_name}.idl
    DEPENDS ${_idl_all} ${PECMAN_IDLC}
    COMMENT "idlc ${_name}.idl"
    VERBATIM)
  list(APPEND _gen_sources ${_gen_dir}/${_name}.c)
endforeach()

# The generated C is compiled apart from pecman::warnings (whose flags are for
# C++) with its own C warning set; it is never -Werror because we do not
# control the generator (it is warning-free with idlc 0.10.2).
add_library(pecman_msg_idl STATIC ${_gen_sources})
set_target_properties(pecman_msg_idl PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_compile_options(pecman_msg_idl PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(pecman_msg_idl PUBLIC ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(pecman_msg_idl PUBLIC CycloneDDS::ddsc)

# pecman::msg: generated types + RAII samples + pure conversions.
pecman_add_library(msg
  SOURCES header.cpp convert_nav.cpp convert_sensor.cpp convert_fleet.cpp markers.cpp
  DEPS pecman::core pecman_msg_idl)

# pecman::dds: participant, typed readers/writers, QoS presets, waitset.
pecman_add_library(dds
  SOURCES dds/error.cpp dds/topic_names.cpp dds/qos.cpp dds/security.cpp dds/security_config.cpp
          dds/participant.cpp dds/endpoint.cpp dds/waitset.cpp
          dds/sample_drop.cpp
  DEPS pecman::msg CycloneDDS::ddsc)

# pecman::dds_testing: unique per-process test domain ids + the loopback config.
if(PECMAN_BUILD_TESTS)
  pecman_add_library(dds_testing
    SOURCES dds/testing/test_domain.cpp
    DEPS pecman::dds)
  target_compile_definitions(pecman_dds_testing PRIVATE PECMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

set(PECMAN_DDS_LOOPBACK_CONFIG ${PROJECT_SOURCE_DIR}/config/dds/cyclonedds-loopback.xml
    CACHE INTERNAL "Cyclone config keeping all traffic on 127.0.0.1")
set(PECMAN_DDS_TSAN_SUPPRESSIONS_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/dds/testing/tsan_suppressions.cpp
    CACHE INTERNAL "ThreadSanitizer suppressions for the uninstrumented libddsc (a source file)")

# pecman_add_dds_test(<name> SOURCES .. DEPS .. [LABELS ..] [TIMEOUT s])
#   Like pecman_add_test, but every ctest entry also gets
#   CYCLONEDDS_URI=file://<repo>/config/dds/cyclonedds-loopback.xml, so DDS
#   traffic stays on 127.0.0.1, and compiles in the TSan suppressions for the
#   uninstrumented libddsc (dds/testing/tsan_suppressions.cpp; no effect
#   without -fsanitize=thread). Default label: integration. Pair it with
#   pecman::dds_testing's testParticipantOptions() so parallel tests never
#   share a domain.
function(pecman_add_dds_test name)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT A_LABELS)
    set(A_LABELS integration)
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 120)
  endif()
  add_executable(${name} ${A_SOURCES} ${PECMAN_DDS_TSAN_SUPPRESSIONS_SOURCE})
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main GTest::gmock
                        pecman::warnings)
  target_compile_definitions(${name} PRIVATE PECMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name}
    PROPERTIES LABELS "${A_LABELS}" TIMEOUT ${A_TIMEOUT}
               ENVIRONMENT "CYCLONEDDS_URI=file://${PECMAN_DDS_LOOPBACK_CONFIG}"
    DISCOVERY_TIMEOUT 60)
endfunction()
