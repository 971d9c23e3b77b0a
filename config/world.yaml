# pecman-world: the simulated world of the full-system demo (docs/WORLD.md
# lists every key and its default). Frames: the world frame is the shared
# planning frame "map"; robots[i].transform is T_i, the pose of the robot's
# SLAM frame "<robot>/map" in "map" - config/central.yaml must use the same
# transforms. Here each SLAM frame starts where its robot starts (as a real
# SLAM does), so every robot's own pose starts at (0, 0, 0).
world:
  scenario: building          # a pecman-sim Table I floor plan ...
  seed: 1                     # ... from this seed (or: walls: FILE, or map: FILE.yaml)
  goal_tolerance: 0.5         # [m] "reached its goal" in world-summary.json
time:
  dt: 0.01                    # physics step [s], run against the wall clock
  max_catch_up: 0.25          # [s] of missed steps re-run after a stall
  pose_rate: 50               # /<robot>/tracked_pose [Hz]
  record_period: 0.1          # --record rows [s]
lidar:
  rays: 360
  range_min: 0.05
  range_max: 10.0
  rate: 10                    # [Hz]
  noise_sigma: 0.01           # [m]
  seed: 1
map:
  resolution: 0.05            # [m/cell]
  rate: 1.0                   # [Hz], only when changed
  margin: 1.0                 # [m] around the world's bounds
pedestrians:
  count: 30
  speed_min: 0.5
  speed_max: 2.0
  radius: 0.3
  seed: 1
robot:                        # defaults for every robot (each may override any of these)
  radius: 0.5
  wheel_radius: 0.1           # the same values as the onboard configs
  track_width: 0.5
  drive: can                  # moved by pecman-motor-sim's encoder frames
  can:
    bus: "unix:/tmp/pecman-demo/{robot}-can"
    profile: pecman
robots:
  - name: robot1
    start: {x: 2.0, y: 2.0, yaw: 0.785398}
    transform: {x: 2.0, y: 2.0, yaw: 0.785398}
    goal: {x: 30.0, y: 30.0}
  - name: robot2
    start: {x: 30.0, y: 30.0, yaw: -2.356194}
    transform: {x: 30.0, y: 30.0, yaw: -2.356194}
    goal: {x: 2.0, y: 2.0}
  - name: robot3
    start: {x: 2.0, y: 30.0, yaw: -0.785398}
    transform: {x: 2.0, y: 30.0, yaw: -0.785398}
    goal: {x: 30.0, y: 2.0}
  - name: robot4
    start: {x: 30.0, y: 2.0, yaw: 2.356194}
    transform: {x: 30.0, y: 2.0, yaw: 2.356194}
    goal: {x: 2.0, y: 30.0}
dds:
  config: dds/cyclonedds-loopback.xml   # all traffic on 127.0.0.1
  # security: {enclave: ../build/pki/enclaves/world}   # DDS Security, off by default
  #   (./tools/pecman pki; docs/RELIABILITY.md "DDS Security")
