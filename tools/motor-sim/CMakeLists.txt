# Motor-controller simulator: pure core (tested) + the pecman-motor-sim tool.
pecman_add_library(motor_sim
  SOURCES motor_sim.cpp
  DEPS pecman::can pecman::core)

add_executable(pecman-motor-sim main.cpp)
target_link_libraries(pecman-motor-sim PRIVATE pecman::motor_sim pecman::can_driver pecman::cli
                      pecman::warnings)

# candump/cansend for any bus spec (the unix transport has no can-utils).
add_executable(pecman-canutil canutil.cpp)
target_link_libraries(pecman-canutil PRIVATE pecman::can_driver pecman::warnings)
