# Unit tests of the world simulator's pure core (tools/world, pecman::world).
pecman_add_test(world_test
  SOURCES config_test.cpp config_input_test.cpp builder_test.cpp diff_drive_test.cpp occupancy_test.cpp lidar_test.cpp
          world_sim_test.cpp
  DEPS pecman::world pecman::motor_sim)
