robot:
  name: robot1
follower:
  lookahead_time: [1, 2]
