# The central server and the libraries it is made of.
add_subdirectory(planner)
foreach(sub coord mapping fleet)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
