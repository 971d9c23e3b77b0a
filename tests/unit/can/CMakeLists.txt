pecman_add_test(can_test
  SOURCES can_frame_test.cpp native_protocol_test.cpp odrive_cansimple_test.cpp
          decode_any_test.cpp
  DEPS pecman::can)
