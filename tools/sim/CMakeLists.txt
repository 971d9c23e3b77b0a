find_package(nlohmann_json 3 REQUIRED)

# The simulator library (used by pecman-sim and the tests).
pecman_add_library(sim
  SOURCES path_follow.cpp smart_bench.cpp known_walls.cpp layout.cpp scenarios.cpp scenario_walls.cpp
          scenario_plans.cpp simulation.cpp simulation_sense.cpp simulation_act.cpp
          result_json.cpp faults.cpp planner_cache.cpp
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

# What the commands share: world options (scenario / --map / --walls) and the
# campaign runner (trial table, worker processes, summary, figures).
pecman_add_library(sim_app
  SOURCES world_options.cpp fault_options.cpp campaign/trial_table.cpp campaign/worker_pool.cpp
          campaign/progress.cpp campaign/summary.cpp campaign/trial_runner.cpp
  DEPS pecman::sim pecman::corridor pecman::mapping pecman::cli nlohmann_json::nlohmann_json)
target_compile_definitions(pecman_sim_app PRIVATE PECMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(pecman-sim main.cpp cmd_plan.cpp cmd_smart_bench.cpp cmd_corridor.cpp cmd_run.cpp
               cmd_campaign.cpp)
target_link_libraries(pecman-sim PRIVATE pecman::sim_app pecman::sim_render
                      nlohmann_json::nlohmann_json pecman::warnings)
