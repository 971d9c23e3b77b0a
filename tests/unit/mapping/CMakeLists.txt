find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
set(_mapping_test_sources
  map_yaml_test.cpp map_image_test.cpp map_loader_test.cpp grid_walls_test.cpp
  wall_diff_test.cpp polyline_test.cpp wall_ingest_test.cpp
  grid_walls_property_test.cpp real_maps_test.cpp)
set(_mapping_test_deps pecman::mapping pecman::mapping_testing opencv_core opencv_imgproc
  opencv_imgcodecs)
pecman_add_test(mapping_test
  SOURCES ${_mapping_test_sources}
  DEPS ${_mapping_test_deps})
# GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3
# (GCC bug 105329); the tests build strings that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(mapping_test PRIVATE -Wno-restrict)
endif()

# The CLI as a function (pecman::map2walls exists when the tools are built).
if(TARGET pecman::map2walls)
  target_sources(mapping_test PRIVATE map2walls_test.cpp)
  target_link_libraries(mapping_test PRIVATE pecman::map2walls)
endif()
