# The corridor stress test (issue 4): ORCA baseline, the CorridorLayer
# adapters (King, ORCA), the corridor scenario, the trial runner (on
# sim::Simulation) and the Fig. 5-style rendering (OpenCV, its own library;
# pecman::corridor links it so pecman-sim needs only pecman::corridor).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
pecman_add_library(corridor_render
  SOURCES corridor_render.cpp
  DEPS pecman::sim pecman::core
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

pecman_add_library(corridor
  SOURCES orca_lp.cpp orca.cpp king_layer.cpp orca_layer.cpp corridor_scenario.cpp
          corridor_trial.cpp corridor_monitor.cpp
  DEPS pecman::sim pecman::coord pecman::core pecman::corridor_render)
