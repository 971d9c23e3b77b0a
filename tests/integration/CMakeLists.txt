# Integration tests (label: integration), one folder per area.
foreach(sub support msg fleet onboard system faults world demo cli slurm realmaps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
