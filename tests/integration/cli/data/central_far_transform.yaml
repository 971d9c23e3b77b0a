robots:
  - name: robot1
    transform: {x: 1e300, y: 0.0, yaw: 0.0}   # every map from robot1 would be rejected
