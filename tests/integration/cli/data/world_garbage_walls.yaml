world:
  walls: garbage.walls
robots:
  - name: robot1
    drive: cmd_vel
