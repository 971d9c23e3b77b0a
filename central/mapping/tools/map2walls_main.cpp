// pecman-map2walls: ROS map_server map -> walls file. See map2walls.cpp.
#include <iostream>

#include "central/mapping/tools/map2walls.hpp"

int main(int argc, char** argv) {
  return pecman::mapping::tools::map2wallsMain(argc, argv, std::cout, std::cerr);
}
