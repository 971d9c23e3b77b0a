pecman_add_test(msg_test
  SOURCES header_test.cpp convert_nav_test.cpp convert_sensor_test.cpp convert_fleet_test.cpp
          markers_test.cpp msg_idl_consistency_test.cpp
  DEPS pecman::msg)
pecman_add_test(dds_unit_test
  SOURCES topic_names_test.cpp qos_test.cpp security_test.cpp domain_id_test.cpp
  DEPS pecman::dds)
