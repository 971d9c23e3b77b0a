# Code shared by the onboard client and the central server.
add_subdirectory(infra)
add_subdirectory(core)
foreach(sub can perception msg)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
