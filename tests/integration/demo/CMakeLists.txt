# Full-system tests (docs/DEMO.md): pecman-demo runs the demo topology as
# separate processes on a small map, headless; plus fault injection.
find_package(nlohmann_json 3 REQUIRED)

pecman_add_test(demo_system_test
  SOURCES demo_system_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300)
target_compile_definitions(demo_system_test PRIVATE
  PECMAN_DEMO_BIN="$<TARGET_FILE:pecman-demo>"
  PECMAN_DEMO_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(demo_system_test pecman-demo)

# The DDS wrapper's fault-injection drop (shared/msg/dds/sample_drop.hpp).
pecman_add_dds_test(demo_sample_drop_test
  SOURCES sample_drop_test.cpp
  DEPS pecman::dds pecman::dds_testing pecman::msg
  LABELS unit)

# docs/DEMO.md's tables of runs come from tools/demo/metrics_table.py.
add_test(NAME demo_metrics_table
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/metrics_table_test.sh ${PROJECT_SOURCE_DIR}/tools/demo/metrics_table.py)
set_tests_properties(demo_metrics_table PROPERTIES LABELS unit)

# docs/RELIABILITY.md's soak numbers come from tools/soak_report.py.
add_test(NAME soak_report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_report_test.sh ${PROJECT_SOURCE_DIR}/tools/soak_report.py)
set_tests_properties(soak_report PROPERTIES LABELS unit)
