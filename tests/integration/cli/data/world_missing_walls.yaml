world:
  walls: no-such-file.walls
robots:
  - name: robot1
    drive: cmd_vel
