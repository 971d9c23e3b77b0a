# pecman-central configuration (docs/CENTRAL.md lists every key).
# Frames: each robot's SLAM frame is "<name>/map"; `transform` is the pose of
# that frame in the shared planning frame (planning.frame), set from the known
# deployment geometry (PECMAN "Map alignment"). config/world.yaml must use the
# same transforms.
log_level: info

dds:
  # domain_id: 0          # default: ROS_DOMAIN_ID, else 0
  # config: file:///abs/path/cyclonedds.xml   # default: CYCLONEDDS_URI
  # security: {enclave: /etc/pecman/pki/enclaves/central}   # DDS Security, off by default:
  #   ./tools/pecman pki; keys and paths in docs/RELIABILITY.md "DDS Security"

planning:
  frame: map
  bounds: [-20.0, -20.0, 20.0, 20.0]   # planning area in "map": xmin, ymin, xmax, ymax [m]
  wall_cell: 1.0                       # wall grid-index cell [m], 0.01..1000
  max_grid_mb: 1024                    # bound on the grids of all robots [MiB] (docs/CENTRAL.md)
  mode: shared                         # shared | independent (PECMAN Phase 2)
  strategy: lazy-eager                 # full | eager | lazy-eager | swift (Phase 3)
  seed: 1
  goal_tolerance: 0.5
  planner:                             # PECMAN/SMART paper defaults (clearance: ours)
    step: 1.0
    clearance: 0.7                     # [m] robot.radius + 0.2: the onboard follower cuts corners;
                                       # 0.5 (= the radius) touched door posts (docs/DEMO.md "Settings")
    gamma_factor: 1.1
    iterations: 5000
    t_rh: 0.8
    t_oh: 0.4
    min_lrz: 1.0
    lsr_dynamic: 16.0
    fallback_samples: 300
    lsr_static: 80.0
    swift_radius: 10.0
    cascade_budget: 256

robot:
  radius: 0.5
  max_speed: 1.0

rates:
  control_hz: 20          # planning + coordination (paper: dt = 0.05 s)
  heartbeat_hz: 20        # /central/heartbeat
  markers_hz: 2           # /fleet/markers (0 = off)
  plan_republish_s: 0.5   # unchanged plans are re-sent this often

timeouts:
  pose_lost_s: 1.0        # no /<robot>/tracked_pose for this long: robot lost
  lost_obstacle_s: 10.0   # a lost robot stays an obstacle at its last pose this long
  stuck_s: 30.0           # no progress to its goal this long (0.5 m nearer or 2 m moved): "stuck" logged

ingest:                   # occupancy grid -> walls (central/mapping ExtractParams)
  tolerance: 0.0          # 0 = 1.5 cells
  min_segment_length: 0.0
  occupied_above: 65      # walls are occupied cells; unknown space is not a wall
  max_grid_cells: 67108864

coord:                    # Global King layer (central/coord), paper: 5 m flee radius
  enabled: true
  flee_radius: 5.0
  seed: 1

threads:
  planner_workers: 0      # 0: one planner thread per robot; N: N workers, robot i on i % N
  max_threads: 40

robots:
  - name: robot1
    transform: {x: 0.0, y: 0.0, yaw: 0.0}
    goal: [10.0, 10.0]
  - name: robot2
    transform: {x: 5.0, y: -5.0, yaw: 1.5707963}
    goal: [-10.0, 10.0]
