world:
  scenario: building
  seed: one
robots:
  - name: robot1
    drive: cmd_vel
