robot:
  name: robot1
follower:
  path_capacity: 99999999999999999999
