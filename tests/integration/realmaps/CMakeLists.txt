# tools/realmap_bench.py (docs/REPRODUCTION.md "Real maps"): one real map,
# an unplaceable map, --resume and bad input (label integration).
if(TARGET pecman-sim)
  add_test(NAME realmap_bench
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realmap_bench_test.sh ${PROJECT_SOURCE_DIR}/tools/realmap_bench.py
                   $<TARGET_FILE_DIR:pecman-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(realmap_bench PROPERTIES LABELS integration TIMEOUT 300)
endif()
