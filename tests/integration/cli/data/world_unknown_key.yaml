world:
  scenario: building
  seed: 1
pedestrian:          # typo of "pedestrians"
  count: 3
robots:
  - name: robot1
    drive: cmd_vel
