// QoS profiles for ROS 2 Humble-compatible topics and the Cyclone QoS they
// produce (the way rmw_cyclonedds_cpp builds them, ROS2-DDS §1.2 / §3).
//
// Every endpoint gets, explicitly: reliability (+ max_blocking_time),
// durability, history, data representation XCDR1 only, liveliness AUTOMATIC
// with infinite lease; writers also writer_data_lifecycle(autodispose=false)
// and, for TRANSIENT_LOCAL, a durability_service with the same history (so a
// late joiner gets `depth` samples, not Cyclone's default 1).
// Difference from rmw: reliable writers block at most max_blocking_time
// (rmw: infinite), so a stuck reader cannot stall dds_write forever; the
// Writer reports that as WriteStatus::kTimedOut.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <memory>

#include "shared/core/result.hpp"

namespace pecman::dds {

using core::Result;

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
enum class EndpointKind { kWriter, kReader };

struct QosProfile {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  std::int32_t depth = 10;  ///< KEEP_LAST depth >= 1; 0 means KEEP_ALL
  /// Reliable writers: longest dds_write may block on a full writer history
  /// (unacknowledged data); >= 0. Ignored for best effort (rmw uses 0).
  std::chrono::nanoseconds max_blocking_time = std::chrono::milliseconds(100);
  /// Readers: drop samples written by our own participant.
  bool ignore_local_participant = false;
};

/// The fleet's presets (docs/DDS.md has the topic table).
namespace qos {
QosProfile sensorData();        ///< BEST_EFFORT, VOLATILE, KEEP_LAST 5 (rmw_qos_profile_sensor_data): scans
QosProfile defaults();          ///< RELIABLE, VOLATILE, KEEP_LAST 10 (rmw default): pose, odom, cmd_vel
QosProfile map();               ///< RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1, 2 s blocking: /map (nav2 map_server)
QosProfile plan();              ///< RELIABLE, VOLATILE, KEEP_LAST 1 (nav2 planner_server): /robotN/plan
QosProfile markers();           ///< RELIABLE, VOLATILE, KEEP_LAST 10 (RViz default QoS(5) matches)
QosProfile markersLatched();    ///< RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1: snapshot-style marker arrays
QosProfile tf();                ///< RELIABLE, VOLATILE, KEEP_LAST 100 (tf2_ros dynamic)
QosProfile tfStatic();          ///< RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 (tf2_ros static broadcaster)
QosProfile tfStaticListener();  ///< RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 100 (tf2_ros static listener)
QosProfile heartbeat();         ///< BEST_EFFORT, VOLATILE, KEEP_LAST 1: loss shows up as a timeout
QosProfile estop();             ///< RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1: latched state for late joiners
QosProfile coordCommand();      ///< RELIABLE, VOLATILE, KEEP_LAST 1: only the newest command matters
QosProfile obstacles();         ///< RELIABLE, VOLATILE, KEEP_LAST 5
QosProfile mapDelta();          ///< RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 256: late joiners get the recent log
QosProfile discoveryInfo();     ///< RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1: ros_discovery_info writer
}  // namespace qos

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

/// The Cyclone QoS of `profile` for a writer or reader. Error for depth < 0
/// or a negative max_blocking_time.
Result<QosPtr> makeQos(const QosProfile& profile, EndpointKind kind);

}  // namespace pecman::dds
