robot:
  name: robot1
  radius: .nan
