# pecman_add_library(<name> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
#   A static library pecman_<name> with the alias pecman::<name>. Its
#   include root is the repository root, so code includes "shared/core/geometry.hpp".
function(pecman_add_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(pecman_${name} STATIC ${A_SOURCES})
  add_library(pecman::${name} ALIAS pecman_${name})
  target_include_directories(pecman_${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(pecman_${name} PUBLIC ${A_DEPS} PRIVATE pecman::warnings ${A_PRIVATE_DEPS})
  set_target_properties(pecman_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# pecman_add_test(<name> SOURCES ... [DEPS ...] [LABELS ...] [TIMEOUT s])
#   A gtest executable; each TEST becomes its own ctest entry with the labels
#   (default: unit).
function(pecman_add_test name)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT A_LABELS)
    set(A_LABELS unit)
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 120)
  endif()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main GTest::gmock pecman::warnings)
  target_compile_definitions(${name} PRIVATE PECMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} PROPERTIES LABELS "${A_LABELS}" TIMEOUT ${A_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()
