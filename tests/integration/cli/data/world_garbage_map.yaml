world:
  map: garbage_map.yaml
robots:
  - name: robot1
    drive: cmd_vel
