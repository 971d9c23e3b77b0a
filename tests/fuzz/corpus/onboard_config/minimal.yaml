robot: robot2
can:
  bus: unix:/tmp/pecman/robot2-can
