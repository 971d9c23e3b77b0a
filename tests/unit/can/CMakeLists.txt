pecman_add_test(can_test
  SOURCES can_frame_test.cpp native_protocol_test.cpp odrive_cansimple_test.cpp
          decode_any_test.cpp
  DEPS pecman::can)

# Cross-check of config/can/*.dbc against the C++ codecs, with Debian's
# python3-canmatrix (python3-cantools is not packaged in Debian 12). Only
# registered when that module is importable by /usr/bin/python3.
add_executable(can_dbc_table dbc_table.cpp)
target_link_libraries(can_dbc_table PRIVATE pecman::can pecman::warnings)
set_target_properties(can_dbc_table PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
find_program(PECMAN_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(_canmatrix_rc 1)
if(PECMAN_SYSTEM_PYTHON3)
  execute_process(COMMAND ${PECMAN_SYSTEM_PYTHON3} -c "import canmatrix.formats"
                  RESULT_VARIABLE _canmatrix_rc OUTPUT_QUIET ERROR_QUIET)
endif()
if(_canmatrix_rc EQUAL 0)
  add_test(NAME can_dbc_crosscheck
           COMMAND ${PECMAN_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/dbc_crosscheck.py
                   --table-exe $<TARGET_FILE:can_dbc_table> --dbc-dir ${PROJECT_SOURCE_DIR}/config/can)
  set_tests_properties(can_dbc_crosscheck PROPERTIES LABELS unit TIMEOUT 60)
else()
  message(STATUS "python3-canmatrix not importable by /usr/bin/python3: can_dbc_crosscheck not registered")
endif()
