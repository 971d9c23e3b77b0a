robot:
  name: robot1
supervisor:
  enabled: []   # every e-stop source off
