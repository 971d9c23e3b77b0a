// WorldSim: the physical world of pecman-world (pure core: no DDS, no
// sockets, no clock; time advances by the dt passed in).
//
// Holds the true walls, the robots' bodies (discs with a heading, world
// frame "map") and the pedestrians. Per physics step the caller moves every
// robot by the body displacement its drive produced (moveRobot), then calls
// finishStep(dt): pedestrians walk (random waypoints, exactly as pecman-sim:
// sim::nextPedestrianLeg), contacts are counted and goals checked.
//
// Physics rules:
//  * a robot never moves through (or into) a wall or out of the bounds: a
//    translation whose swept disc would come closer than the robot's radius
//    to a wall is refused (the robot keeps its position, the rotation still
//    happens: a disc turning in place touches nothing); a refused step
//    counts in wall_blocked_steps and, if the previous step was free, as one
//    wall collision (a contact onset, reported through drainContacts);
//  * robots do not block robots or pedestrians (as in pecman-sim): overlaps
//    are counted (onsets per pair, plus steps in contact) and reported.
// Deterministic for a given seed. Single-threaded.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "shared/core/pose.hpp"
#include "shared/core/rng.hpp"
#include "shared/core/wall_map.hpp"
#include "tools/sim/simulation.hpp"
#include "tools/world/world_config.hpp"

namespace pecman::world {

struct RobotStats {
  double distance = 0.0;          ///< [m] travelled (accepted translations)
  int wall_collisions = 0;        ///< onsets of refused motion
  int wall_blocked_steps = 0;     ///< steps whose translation was refused
  int robot_contacts = 0;         ///< onsets of overlap with another robot
  int robot_contact_steps = 0;
  int pedestrian_contacts = 0;    ///< onsets of overlap with a pedestrian
  /// ... of which the robot was driving towards the pedestrian (faster than
  /// kDrivingSpeed); the others are pedestrians walking into a robot that
  /// stood or drove away (pedestrians do not avoid robots).
  int pedestrian_contacts_driving = 0;
  int pedestrian_contact_steps = 0;
  /// Smallest centre distance minus both radii over the run [m] (negative:
  /// overlap); infinity while there was no other robot / no pedestrian.
  double min_robot_gap = std::numeric_limits<double>::infinity();
  double min_pedestrian_gap = std::numeric_limits<double>::infinity();
  bool reached = false;           ///< came within goal_tolerance of its goal
  double reached_t = -1.0;        ///< [s] sim time it first did
  double min_goal_distance = -1.0;///< [m] closest approach (-1: no goal)
};

struct Contact {
  enum class Kind : std::uint8_t { kWall, kRobot, kPedestrian };
  Kind kind = Kind::kWall;
  double t = 0.0;                 ///< [s] sim time
  std::size_t robot = 0;
  int other = -1;                 ///< robot or pedestrian index, -1 for walls
  core::Vec2 at{0.0, 0.0};        ///< robot position (world)
};
const char* toString(Contact::Kind k);

struct RobotBody {
  std::string name;
  core::Pose2 pose;               ///< world frame "map"
  double radius = 0.5;
  std::optional<core::Vec2> goal;
  core::Twist2 twist;             ///< body velocity over the last step
  RobotStats stats;
  bool blocked = false;           ///< last step's translation was refused
};

class WorldSim {
 public:
  /// starts[i] and goals[i] for robots[i]; the poses must be valid (the
  /// builder checks them against the walls). Pedestrians stay where
  /// `walkable` holds, if given (BuiltWorld::walkable: a map's known-free cells).
  WorldSim(core::WallMap walls, const std::vector<RobotParams>& robots, const std::vector<core::Pose2>& starts,
           const std::vector<std::optional<core::Vec2>>& goals, const PedestrianParams& peds,
           double goal_tolerance, sim::SolidFn walkable = {});

  /// Moves robot i by ds [m] along an arc turning dtheta [rad] (body frame),
  /// subject to the wall rule. Call at most once per robot per step.
  void moveRobot(std::size_t i, double ds, double dtheta);
  /// Ends the step: pedestrians walk dt, contacts and goals, time += dt.
  void finishStep(double dt);

  /// The discs robot i's LiDAR can see within `range` (pedestrians and the
  /// other robots), into `out` (cleared first).
  void bodiesAround(std::size_t i, double range, std::vector<core::Circle>& out) const;

  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  const core::WallMap& walls() const { return walls_; }
  const std::vector<RobotBody>& robots() const { return robots_; }
  const std::vector<sim::Pedestrian>& pedestrians() const { return peds_; }
  double pedestrianRadius() const { return ped_cfg_.ped_radius; }
  /// Contacts since the last call (appended to out).
  void drainContacts(std::vector<Contact>& out);

 private:
  void walkPedestrians(double dt);
  void countContacts();

  core::WallMap walls_;
  sim::SolidFn walkable_;
  std::vector<RobotBody> robots_;
  std::vector<sim::Pedestrian> peds_;
  sim::SimConfig ped_cfg_;        // pedestrian radius and speeds, as pecman-sim reads them
  core::Rng rng_;
  double goal_tolerance_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::vector<double> step_ds_, step_dtheta_;
  std::vector<char> robot_touch_;  // [i * n + j]
  std::vector<char> ped_touch_;    // [i * peds + k]
  std::vector<Contact> contacts_;
};

}  // namespace pecman::world
