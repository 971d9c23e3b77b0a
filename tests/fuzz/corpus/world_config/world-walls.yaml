# A walls file (shared/core/walls_io.hpp format) with explicit starts; robot2
# is moved by an ODrive-profile pecman-motor-sim on its own unix CAN bus:
#   pecman-motor-sim --bus unix:/tmp/pecman-walls/robot2-can --profile odrive &
#   pecman-world --config config/examples/world-walls.yaml
world: {walls: ../../tests/data/building41.walls}
lidar: {rate: 20}
map: {resolution: 0.1}
robots:
  - name: robot1
    start: {x: 3.0, y: 16.0, yaw: 0.0}
    goal: {x: 29.0, y: 16.0}
  - name: robot2
    start: {x: 29.0, y: 16.0, yaw: 3.141593}
    transform: {x: 29.0, y: 16.0, yaw: 3.141593}
    drive: can
    can: {bus: "unix:/tmp/pecman-walls/{robot}-can", profile: odrive, left_node: 0, right_node: 1,
          gear_ratio: 1.0, left_sign: 1, right_sign: -1}
dds: {config: ../dds/cyclonedds-loopback.xml}
