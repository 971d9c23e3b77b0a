# pecman::onboard_core: the onboard control-loop cores (follower, e-stop
# supervisor, limiter, motor link). Pure: no DDS, sockets or threads.
pecman_add_library(onboard_core
  SOURCES path_follower.cpp estop_supervisor.cpp velocity_limiter.cpp stop_zone.cpp
          motor_link.cpp external_estop.cpp control_core.cpp clearance_guard.cpp
  DEPS pecman::can pecman::core)
