robot:
  name: robot1
  wheel_radus: 0.1    # typo of wheel_radius
