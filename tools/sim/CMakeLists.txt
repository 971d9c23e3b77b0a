find_package(nlohmann_json 3 REQUIRED)

# The simulator library (used by pecman-sim and the tests).
pecman_add_library(sim
  SOURCES path_follow.cpp smart_bench.cpp
  DEPS pecman::planner pecman::core)

# Command-line plumbing shared by the project's tools.
pecman_add_library(cli
  SOURCES cli_args.cpp
  DEPS pecman::core)

# The corridor stress test (issue 4; tools/sim/corridor, owned by coord).
add_subdirectory(corridor)

add_executable(pecman-sim main.cpp cmd_plan.cpp cmd_smart_bench.cpp cmd_corridor.cpp)
target_link_libraries(pecman-sim PRIVATE pecman::sim pecman::corridor pecman::cli nlohmann_json::nlohmann_json
                      pecman::warnings)
