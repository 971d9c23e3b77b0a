# pecman::can: pure CAN frame codecs (own protocol + ODrive CANSimple).
# Links only shared/core: no sockets, no Linux headers.
pecman_add_library(can
  SOURCES can_frame.cpp native_protocol.cpp odrive_cansimple.cpp decode_any.cpp
  DEPS pecman::core)
