find_package(nlohmann_json 3 REQUIRED)

# The simulator library (used by pecman-sim and the tests).
pecman_add_library(sim
  SOURCES path_follow.cpp smart_bench.cpp known_walls.cpp layout.cpp scenarios.cpp
          scenario_plans.cpp simulation.cpp simulation_sense.cpp simulation_act.cpp
          result_json.cpp
  DEPS pecman::planner pecman::core nlohmann_json::nlohmann_json)

# Command-line plumbing shared by the project's tools.
pecman_add_library(cli
  SOURCES cli_args.cpp
  DEPS pecman::core)

# The corridor stress test (issue 4; tools/sim/corridor, owned by coord).
add_subdirectory(corridor)

# Rendering (OpenCV) for --render and the docs' pictures.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
pecman_add_library(sim_render
  SOURCES render/render.cpp
  DEPS pecman::sim ${OpenCV_LIBS})
target_include_directories(pecman_sim_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

add_executable(pecman-sim main.cpp cmd_plan.cpp cmd_smart_bench.cpp cmd_corridor.cpp cmd_run.cpp
               world_options.cpp)
target_link_libraries(pecman-sim PRIVATE pecman::sim pecman::sim_render pecman::corridor
                      pecman::mapping pecman::cli nlohmann_json::nlohmann_json pecman::warnings)
