// Plain fleet-level types shared by the coordinator, the planner front end,
// the message adapters and the onboard client.
#pragma once

#include <cstdint>

#include "shared/core/geometry.hpp"

namespace pecman::core {

/// A dynamic obstacle (pedestrian, other robot) as tracked by perception.
struct TrackedObstacle {
  std::uint32_t id = 0;     ///< track id, stable while the track lives
  Vec2 pos{0.0, 0.0};       ///< centre in the map frame [m]
  Vec2 vel{0.0, 0.0};       ///< estimated velocity [m/s]
  double radius = 0.3;      ///< [m]
};

/// What the corridor-coordination layer (King / flee / push) asks a robot to
/// do. kFollow: follow the planner's path. kKing: this robot is the King and
/// follows its path ignoring other robots. kFlee: drive straight to `target`
/// (move out of the King's way). kPushed: moved back along the King's heading
/// to `target`. kHold: stand still.
enum class CoordMode : std::uint8_t { kFollow = 0, kKing = 1, kFlee = 2, kPushed = 3, kHold = 4 };

/// "follow", "king", "flee", "pushed", "hold" (logs, result files).
inline const char* toString(CoordMode m) {
  switch (m) {
    case CoordMode::kFollow: return "follow";
    case CoordMode::kKing: return "king";
    case CoordMode::kFlee: return "flee";
    case CoordMode::kPushed: return "pushed";
    case CoordMode::kHold: return "hold";
  }
  return "?";
}

struct CoordCommand {
  CoordMode mode = CoordMode::kFollow;
  Vec2 target{0.0, 0.0};   ///< [m], map frame; used by kFlee and kPushed
  double max_speed = 0.0;  ///< [m/s]; 0 = the robot's own limit
  std::int32_t king = -1;  ///< index of the current King robot, -1 if none
};

}  // namespace pecman::core
