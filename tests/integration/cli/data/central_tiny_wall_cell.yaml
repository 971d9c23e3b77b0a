planning:
  wall_cell: 1e-6   # used to cost 647 MB of wall index
robots:
  - name: robot1
