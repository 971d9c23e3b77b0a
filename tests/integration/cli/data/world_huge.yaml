world:
  scenario: building
  seed: 1
lidar:
  rays: 1e300
robots:
  - name: robot1
    drive: cmd_vel
