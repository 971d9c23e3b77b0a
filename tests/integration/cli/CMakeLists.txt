# Bad input to every binary (docs/RELIABILITY.md "Bad input"): a data-driven
# runner (run_bad_input.py + cases.txt) starts each binary with bad command
# lines, configs and files, and checks a non-zero exit (no signal, no
# sanitizer report, no hang) and a message that names the bad input.
# One ctest per binary, label integration.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/integration/cli: python3 not found, bad-input tests not registered")
  return()
endif()
foreach(_bin pecman-central pecman-onboard pecman-world pecman-sim pecman-map2walls pecman-motor-sim
             pecman-canutil pecman-demo)
  if(TARGET ${_bin})
    add_test(NAME cli.bad_input.${_bin}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_input.py
                     --bin-dir $<TARGET_FILE_DIR:${_bin}> --only ${_bin}
                     --cases ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt
                     --work ${CMAKE_CURRENT_BINARY_DIR}/work-${_bin})
    set_tests_properties(cli.bad_input.${_bin} PROPERTIES LABELS integration TIMEOUT 600)
  endif()
endforeach()

# pecman-world and pecman-onboard processes under bad DDS samples.
if(TARGET pecman-world AND TARGET pecman-onboard AND TARGET pecman::dds_testing)
  pecman_add_dds_test(bad_topics_test
    SOURCES bad_topics_test.cpp
    DEPS pecman::dds pecman::msg pecman::dds_testing pecman::test_process
    TIMEOUT 180)
  target_compile_definitions(bad_topics_test PRIVATE PECMAN_WORLD_EXE="$<TARGET_FILE:pecman-world>"
                             PECMAN_ONBOARD_EXE="$<TARGET_FILE:pecman-onboard>")
  add_dependencies(bad_topics_test pecman-world pecman-onboard)
endif()
