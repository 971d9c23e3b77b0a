# Fuzz targets (docs/RELIABILITY.md "Fuzzing"). Each target is one
# LLVMFuzzerTestOneInput (tests/fuzz/<name>_fuzz.cpp) built twice:
#   - pecman-fuzz-replay-<name> (any compiler, always): replays the seed corpus
#     tests/fuzz/corpus/<name>/ and the regression inputs
#     tests/fuzz/regressions/<name>/ through the entry point; ctest
#     fuzz.<name>.replay, label `fuzz`. CI runs these with gcc and under asan.
#   - pecman-fuzz-<name> (clang and PECMAN_BUILD_FUZZ=ON: the `fuzz` preset):
#     the libFuzzer executable (-fsanitize=fuzzer with ASan + UBSan from
#     PECMAN_SANITIZE); `./tools/pecman fuzz` builds and runs them.
option(PECMAN_BUILD_FUZZ "Build the libFuzzer executables (clang only; preset 'fuzz')" OFF)

set(_pecman_libfuzzer OFF)
if(PECMAN_BUILD_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(_pecman_libfuzzer ON)
  else()
    message(WARNING "PECMAN_BUILD_FUZZ needs clang (libFuzzer); ${CMAKE_CXX_COMPILER_ID} builds only the replay tests")
  endif()
endif()

add_custom_target(pecman-fuzz-all)         # the libFuzzer executables
add_custom_target(pecman-fuzz-replay-all)  # the replay executables (CI, sanitizer builds)

# pecman_add_fuzz_target(<name> SOURCES .. DEPS .. [FLAGS ..])
#   FLAGS: libFuzzer flags for this target (e.g. -max_len=N), written to
#   <build>/tests/fuzz/<name>.flags, which `pecman fuzz` passes to the run.
#   A `<base>_deep` target (the expensive properties of <base>, kept out of
#   the fast target) shares <base>'s seeds and regression inputs, plus its own
#   regressions/<base>_deep/ (tools/lib/cmd-fuzz.sh does the same).
function(pecman_add_fuzz_target name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS;FLAGS" ${ARGN})
  string(REGEX REPLACE "_deep$" "" base ${name})
  add_library(pecman_fuzz_${name} OBJECT ${A_SOURCES})
  target_include_directories(pecman_fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(pecman_fuzz_${name} PUBLIC ${A_DEPS} PRIVATE pecman::warnings)

  add_executable(pecman-fuzz-replay-${name} replay_main.cpp)
  target_include_directories(pecman-fuzz-replay-${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(pecman-fuzz-replay-${name} PRIVATE pecman_fuzz_${name} pecman::warnings)
  set_target_properties(pecman-fuzz-replay-${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set(_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${base})
  if(NOT base STREQUAL name)
    list(APPEND _regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz.${name}.replay
           COMMAND pecman-fuzz-replay-${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${base} --optional ${_regressions})
  set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz TIMEOUT 300)
  add_dependencies(pecman-fuzz-replay-all pecman-fuzz-replay-${name})

  if(_pecman_libfuzzer)
    target_compile_options(pecman_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_executable(pecman-fuzz-${name} $<TARGET_OBJECTS:pecman_fuzz_${name}>)
    target_link_libraries(pecman-fuzz-${name} PRIVATE ${A_DEPS})
    target_link_options(pecman-fuzz-${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(pecman-fuzz-all pecman-fuzz-${name})
    list(JOIN A_FLAGS "\n" _flags)
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.flags "${_flags}\n")
  endif()
endfunction()

pecman_add_fuzz_target(can_frames SOURCES can_frames_fuzz.cpp DEPS pecman::can)
pecman_add_fuzz_target(candump SOURCES candump_fuzz.cpp DEPS pecman::can)
pecman_add_fuzz_target(walls_text SOURCES walls_text_fuzz.cpp DEPS pecman::core)
pecman_add_fuzz_target(walls_text_deep SOURCES walls_text_deep_fuzz.cpp DEPS pecman::core)
if(TARGET pecman::mapping)
  pecman_add_fuzz_target(map_yaml SOURCES map_yaml_fuzz.cpp DEPS pecman::mapping)
  pecman_add_fuzz_target(map_image SOURCES map_image_fuzz.cpp DEPS pecman::mapping)
  pecman_add_fuzz_target(map_image_deep SOURCES map_image_deep_fuzz.cpp DEPS pecman::mapping)
endif()
if(TARGET pecman::fleet_core)
  pecman_add_fuzz_target(fleet_config SOURCES fleet_config_fuzz.cpp DEPS pecman::fleet_core)
endif()
if(TARGET pecman::onboard_core)
  pecman_add_fuzz_target(can_estop_edge SOURCES can_estop_edge_fuzz.cpp DEPS pecman::onboard_core)
endif()
if(TARGET pecman::onboard_app)
  pecman_add_fuzz_target(onboard_config SOURCES onboard_config_fuzz.cpp DEPS pecman::onboard_app)
  pecman_add_fuzz_target(dds_samples SOURCES dds_samples_fuzz.cpp dds_sample_builder.cpp
                         DEPS pecman::onboard_app pecman::msg)
endif()
if(TARGET pecman::world)
  pecman_add_fuzz_target(world_config SOURCES world_config_fuzz.cpp DEPS pecman::world)
endif()
if(TARGET pecman::sim_app)
  # The campaign's trials.csv reader. trial_table.cpp needs only pecman::core (and infra),
  # so it is compiled into the target (coverage-instrumented with it) instead
  # of linking the whole campaign runner (pecman::sim_app: simulator, corridor,
  # OpenCV) for one file.
  pecman_add_fuzz_target(trials_csv SOURCES trials_csv_fuzz.cpp ${PROJECT_SOURCE_DIR}/tools/sim/campaign/trial_table.cpp
                         DEPS pecman::core pecman::infra)
endif()

# `pecman fuzz` itself (tools/lib/cmd-fuzz.sh) with fake fuzzers: a finding or
# a non-zero fuzzer exit fails the command.
add_test(NAME fuzz.cmd_fuzz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmd_fuzz_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(fuzz.cmd_fuzz PROPERTIES LABELS fuzz TIMEOUT 60)

# Coverage feedback for libFuzzer: instrument the project's own libraries the
# targets link (third-party libraries stay uninstrumented).
if(_pecman_libfuzzer)
  foreach(_lib core can mapping msg fleet_core onboard_app onboard_core perception world planner coord sim
               can_driver dds)
    if(TARGET pecman_${_lib})
      target_compile_options(pecman_${_lib} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endif()
