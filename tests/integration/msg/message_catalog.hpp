// The message types the integration tests send, with a topic suffix and QoS
// preset each. Shared by the tests and the echo peer (dds_echo_peer.cpp).
#pragma once

#include "shared/msg/dds/qos.hpp"
#include "shared/msg/types.hpp"

namespace pecman::msgtest {

namespace idl = msg::idl;
namespace qos = dds::qos;

/// Calls f.template operator()<T>(name, qos) for every top-level wire type.
template <class F>
void forEachMessageType(F&& f) {
  f.template operator()<idl::OccupancyGrid>("map", qos::map());
  f.template operator()<idl::LaserScan>("scan", qos::sensorData());
  f.template operator()<idl::PoseStamped>("pose", qos::defaults());
  f.template operator()<idl::PoseWithCovarianceStamped>("initialpose", qos::defaults());
  f.template operator()<idl::Path>("plan", qos::plan());
  f.template operator()<idl::Twist>("cmd_vel", qos::defaults());
  f.template operator()<idl::TwistStamped>("cmd_vel_stamped", qos::defaults());
  f.template operator()<idl::Odometry>("odom", qos::defaults());
  f.template operator()<idl::TFMessage>("tf", qos::tf());
  f.template operator()<idl::TransformStamped>("transform", qos::defaults());
  f.template operator()<idl::Bool>("estop_request", qos::defaults());
  f.template operator()<idl::Marker>("marker", qos::markers());
  f.template operator()<idl::MarkerArray>("markers", qos::markersLatched());
  f.template operator()<idl::ObstacleArray>("obstacles", qos::obstacles());
  f.template operator()<idl::CoordCommand>("coord", qos::coordCommand());
  f.template operator()<idl::Heartbeat>("heartbeat", qos::heartbeat());
  f.template operator()<idl::EstopState>("estop_state", qos::estop());
  f.template operator()<idl::MapDelta>("map_delta", qos::mapDelta());
  f.template operator()<idl::ParticipantEntitiesInfo>("discovery_info", qos::discoveryInfo());
}

}  // namespace pecman::msgtest
