# Two robots driven directly by /<robot>/cmd_vel (no onboard, no CAN):
#   pecman-world --config config/examples/world-cmd-vel.yaml
# Starts, goals and yaws come from the scenario's cross mode; robot2's SLAM
# frame is rotated and shifted to exercise the transforms.
world: {scenario: office, seed: 4}
pedestrians: {count: 10}
robots:
  - name: robot1
  - name: robot2
    transform: {x: 5.0, y: -3.0, yaw: 1.2}
dds: {config: ../dds/cyclonedds-loopback.xml}
