pecman_add_test(coord_test
  SOURCES king_select_test.cpp push_test.cpp flee_test.cpp standoff_test.cpp
  DEPS pecman::coord)

# Sim-side tests (tools/sim/corridor): only when the tools are built.
if(TARGET pecman_corridor)
  find_package(OpenCV 4 REQUIRED COMPONENTS core videoio)  # reads the animation back
  pecman_add_test(corridor_test
    SOURCES orca_test.cpp corridor_layers_test.cpp corridor_monitor_test.cpp
    DEPS pecman::corridor opencv_core opencv_videoio)
  # End to end on the simulator (a few seconds).
  pecman_add_test(corridor_trial_test
    SOURCES corridor_trial_test.cpp
    DEPS pecman::corridor
    LABELS integration)
  # docs/COORDINATION.md's results table comes from tools/sim/corridor_table.py.
  if(TARGET pecman-sim)
    add_test(NAME corridor_table
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corridor_table_test.sh $<TARGET_FILE:pecman-sim>
                     ${PROJECT_SOURCE_DIR}/tools/sim/corridor_table.py)
    set_tests_properties(corridor_table PROPERTIES LABELS integration)
  endif()
endif()
