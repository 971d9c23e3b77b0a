# pecman-demo: the full-system demo launcher (docs/DEMO.md). Runs the real
# processes (pecman-world, pecman-central, pecman-onboard, pecman-motor-sim)
# and records, measures and draws what they did.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(nlohmann_json 3 REQUIRED)

# The generated configs' YAML tree and emitter (unit-tested alone).
pecman_add_library(demo_yaml
  SOURCES demo_yaml.cpp
  DEPS pecman::infra_yaml)

pecman_add_library(demo_launch
  SOURCES demo_options.cpp demo_config.cpp child_process.cpp observer.cpp can_watch.cpp
          demo_metrics.cpp demo_render.cpp demo_run.cpp demo_run_faults.cpp
  DEPS pecman::world pecman::sim pecman::dds pecman::msg pecman::can_driver pecman::cli
       pecman::demo_yaml pecman::infra_yaml nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_compile_definitions(pecman_demo_launch PRIVATE PECMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(pecman-demo main.cpp)
target_link_libraries(pecman-demo PRIVATE pecman::demo_launch pecman::warnings)
# The demo needs the processes it runs next to it (bin/).
add_dependencies(pecman-demo pecman-central pecman-world pecman-onboard pecman-motor-sim)
