robot:
  max_speed: 1.0
  max_speed: 50.0   # given twice: the first used to win, this one was not even validated
robots:
  - name: robot1
