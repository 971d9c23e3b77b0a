world:
  walls: /dev/zero
robots:
  - name: robot1
