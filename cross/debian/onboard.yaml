# /etc/pecman/onboard.yaml: configuration of pecman-onboard on this robot.
# (Default shipped by the pecman-onboard package; a dpkg conffile, so local
# edits survive upgrades. `./tools/pecman flash --config FILE` replaces it.)

# CAN bus to the motor controllers. pecman-can-setup (ExecStartPre of
# pecman-onboard.service) configures the interface from these keys before
# the service starts.
can:
  interface: can0        # SocketCAN interface; vcan0 = virtual bus (bench)
  bitrate: 500000        # bit/s (classic CAN, 10000..1000000)
  restart_ms: 100        # bus-off auto-recovery delay in ms, 0 = off
