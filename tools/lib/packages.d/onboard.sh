# Onboard client / CAN area (shared/can, onboard/, tools/motor-sim).
# python3-canmatrix: loads config/can/*.dbc for the can_dbc_crosscheck unit
# test (python3-cantools is not packaged in Debian 12).
# can-utils: candump/cansend/canplayer for real or virtual SocketCAN buses.
PECMAN_PACKAGES+=(python3-canmatrix can-utils)
