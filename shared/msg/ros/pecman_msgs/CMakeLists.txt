# ROS 2 (Humble) interface package for PECMAN's own topics. Not part of the
# PECMAN build: copy or symlink this folder into a colcon workspace
# (src/pecman_msgs) and `colcon build --packages-select pecman_msgs`, then
# `source install/setup.bash` so `ros2 topic echo` and RViz can decode them.
cmake_minimum_required(VERSION 3.8)
project(pecman_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Obstacle.msg"
  "msg/ObstacleArray.msg"
  "msg/CoordCommand.msg"
  "msg/Heartbeat.msg"
  "msg/EstopState.msg"
  "msg/Wall.msg"
  "msg/MapDelta.msg"
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
