robot:
  name: robot1
can:
  bus: unix:/tmp/pecman-cli-test-bus
  profile: canopen
