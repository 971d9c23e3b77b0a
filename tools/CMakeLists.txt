# Simulator, benchmarks and other tools.
foreach(sub sim bench world motor-sim demo)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
