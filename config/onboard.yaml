# pecman-onboard configuration (installed as /etc/pecman/onboard.yaml by the
# pecman-onboard package; a dpkg conffile). Every key is optional: the
# values below are the defaults unless marked "example". Unknown keys are
# errors. "{robot}" is replaced by the robot name (robot.name or --robot).
# Reference: docs/ONBOARD.md.

robot:
  name: robot1            # ROS name token; also the /<robot> topic namespace
  radius: 0.5             # [m] default stop-zone front = radius, width = 2 * radius
  max_speed: 1.0          # [m/s] default limiter.max_v and follower.desired_speed
  wheel_radius: 0.1       # [m]  (same values as the world simulator)
  track_width: 0.5        # [m]
  max_wheel_speed: 30.0   # [rad/s] per wheel
  lidar_mount: {x: 0.0, y: 0.0, yaw: 0.0}   # LiDAR pose in the base frame

frames:
  map: "{robot}/map"          # SLAM frame: plan, pose, map, coord targets, obstacles
  scan: "{robot}/base_link"   # frame of /<robot>/scan

topics:
  namespace: "/{robot}"                   # /robot1/plan, /robot1/coord, ...
  central_heartbeat: /central/heartbeat

dds:
  # domain_id: 0          # default: ROS_DOMAIN_ID, else 0
  config: ""              # Cyclone XML or file:// URI; "" = CYCLONEDDS_URI
  # security: {enclave: /etc/pecman/pki/enclaves/{robot}}   # example; DDS Security is off by
  #   default (./tools/pecman pki; docs/RELIABILITY.md "DDS Security")
  publish_period: 0.05    # [s] e-stop state is published at most this late
  heartbeat_period: 0.1   # [s] /<robot>/heartbeat
  central_degraded_ok: true

control:
  rate_hz: 50             # fixed-rate control loop

follower:                 # regulated pure pursuit (onboard/core/path_follower.hpp)
  # desired_speed: 1.0    # default robot.max_speed
  lookahead_time: 1.5
  min_lookahead: 0.3
  max_lookahead: 0.9
  regulated_min_radius: 0.9
  regulated_min_speed: 0.1
  approach_distance: 0.8
  min_approach_speed: 0.05
  goal_tolerance: 0.1
  max_w: 1.5
  rotate_min_angle: 0.785
  rotate_speed: 1.0
  max_reverse_distance: 1.0
  search_distance: 3.0
  path_capacity: 4096     # poses; longer plans are rejected
  clearance_guard: false  # keep the body clear of the live scan (onboard/core/clearance_guard.hpp);
                          # off: it doubled the demo's team time (docs/ONBOARD.md)
  clearance_margin: 0.1   # [m] wanted clearance beyond robot.radius (the carrot is pulled in)
  clearance_horizon: 0.5  # [s] the commanded arc checked this far ahead
  clearance_scan_age: 0.5 # [s] older scans are not used
  clearance_points: 2048  # scan points kept (more returns are decimated)

supervisor:               # e-stop sources and timeouts (docs/CAN.md "E-stop reasons")
  plan_timeout: 1.0       # [s] only while following (FOLLOW/KING); an older plan stops the robot (no latch)
  central_timeout: 0.15   # [s] /central/heartbeat age at which the wheels are at zero
  central_stop_ramp: 0.05 # [s] controlled stop (no latch) ramps to zero over this, before central_timeout
  central_grace: 1.0      # [s] a heartbeat older than this latches the e-stop (docs/ONBOARD.md "Link loss")
  pose_timeout: 0.5       # [s] /<robot>/tracked_pose older than this: stop (no latch)
  pose_grace: 2.0         # [s] older than this: latched e-stop
  motor_timeout: 0.35     # [s] motor-controller heartbeat older than this: stop (no latch)
  motor_grace: 1.0        # [s] older than this: latched e-stop
  enabled: [all]          # or a list: plan_stale, central_lost, pose_stale, obstacle_in_zone,
                          # scan_in_zone, motor_lost, motor_fault, bus_down, bus_off, external
  reset_clear_time: 0.25  # [s] a reset acts once every source was clear this long
  reset_window: 2.0       # [s] a reset request stays pending this long

limiter:
  # max_v: 1.0            # default robot.max_speed
  min_v: -0.2
  max_w: 1.5
  max_accel: 0.8
  max_decel: 1.5
  max_jerk: 4.0
  max_ang_accel: 3.0
  max_ang_jerk: 15.0

stop_zone:
  # front: 0.5            # default robot.radius
  length: 0.25
  # width: 1.0            # default 2 * robot.radius
  time_headway: 0.5
  predict_time: 0.6       # [s] tracked obstacles also count where their velocity takes them this soon
  min_points: 3

perception:               # residual clustering (shared/perception) against the own map
  residual_distance: 0.15
  cluster_gap: 0.25
  min_points: 8
  persistence: 1.0
  max_cluster_radius: 1.0
  min_radius: 0.1
  association_gate: 0.7
  track_timeout: 0.5
  max_tracks: 64
  occupied_threshold: 65  # map cells >= this are walls
  max_walls: 200000
  wall_index_cell: 0.5
  max_map_cells: 16777216
  require_map: true       # no /obstacles before the first map
  max_scan_ranges: 4096

can:
  bus: socketcan:can0     # or unix:/tmp/pecman-demo/{robot}-can (virtual bus, tests/demo)
  bitrate: 500000         # read by pecman-can-setup (ExecStartPre)
  restart_ms: 100
  profile: pecman         # pecman (own protocol) or odrive (CANSimple)
  node: 1                 # pecman: controller node 1..15
  left_node: 0            # odrive: axis nodes
  right_node: 1
  gear_ratio: 1.0         # odrive: motor rev per wheel rev
  left_sign: 1
  right_sign: -1
  input_mode: passthrough # odrive: passthrough or vel_ramp
  send_estop: true        # odrive: Estop frame once per e-stop
  host_heartbeat_period: 0.1
  rearm_period: 0.5

threads:
  realtime: auto          # SCHED_FIFO for the control and CAN threads: on, auto, off
  control_priority: 70
  can_rx_priority: 75
  lock_memory: false      # mlockall (raises RSS to every mapped page)
