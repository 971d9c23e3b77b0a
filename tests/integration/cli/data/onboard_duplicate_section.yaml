robot:
  name: robot1
limiter:
  max_v: 1.0
# appended later to slow the robot down; the first section used to win
limiter:
  max_v: 0.3
