world:
  scenario: building
  seed: 1
lidar:
  range_max: .nan
robots:
  - name: robot1
    drive: cmd_vel
