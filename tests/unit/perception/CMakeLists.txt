# Generator of the SYNTHETIC scan log in data/ (run by hand; see data/README.md).
add_executable(pecman-gen-scanlog gen_scan_log.cpp)
target_link_libraries(pecman-gen-scanlog PRIVATE pecman::perception pecman::warnings)
set_target_properties(pecman-gen-scanlog PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

pecman_add_test(perception_test
  SOURCES residual_tracker_test.cpp scan_log_test.cpp alloc_counter.cpp
  DEPS pecman::perception)
