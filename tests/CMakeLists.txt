# Test suite. Labels: unit, integration, hil, fuzz (see README "Tests").
foreach(sub unit integration hil fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
