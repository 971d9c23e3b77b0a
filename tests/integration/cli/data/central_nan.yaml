robot:
  radius: .nan
robots:
  - name: robot1
    transform: {x: 0.0, y: 0.0, yaw: 0.0}
    goal: [10.0, 10.0]
