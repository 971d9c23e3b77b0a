// ResidualTracker: dynamic obstacles from LiDAR points the static map cannot
// explain (PECMAN paper, "Shared perception and execution").
//
// Per scan (update):
//  1. beams -> map-frame points (returns outside [range_min, range_max] or
//     non-finite are skipped; at most max_points are used);
//  2. residual = farther than residual_distance from every known wall and
//     outside every `exclude` circle (robots whose positions are known);
//  3. clustering in scan order: consecutive residual points closer than
//     cluster_gap form a cluster (the last and first beams join for 360 deg
//     scans); clusters with fewer than min_points points or a radius above
//     max_cluster_radius are discarded;
//  4. tracking: clusters are associated greedily with the nearest predicted
//     track inside association_gate; an alpha-beta filter estimates
//     position and velocity; a track not observed for track_timeout is
//     dropped (its persistence restarts if it comes back);
//  5. output: tracks observed continuously for at least `persistence`,
//     positions predicted to the scan time.
// Cluster geometry is approximate: radius = max(min_radius, half the chord
// of the visible arc, max point distance from the centroid); the centre is
// the centroid pushed away from the sensor by 2/pi * radius (the centroid of
// a visible half circle).
//
// Memory: every buffer is sized in the constructor from the capacities;
// update() never allocates. Cost O(beams * wall-grid lookups + clusters *
// tracks). Time t [s] is passed in. Single-threaded.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "shared/core/fleet_types.hpp"
#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::perception {

struct TrackerParams {
  double residual_distance = 0.15;   ///< [m] farther than this from all walls = residual
  double cluster_gap = 0.25;         ///< [m] max gap between neighbouring points of a cluster
  std::uint32_t min_points = 8;      ///< paper: 8
  double persistence = 1.0;          ///< [s] paper: 1.0
  double max_cluster_radius = 1.0;   ///< [m] larger blobs are not obstacles (unmapped walls)
  double min_radius = 0.10;          ///< [m] floor of the reported radius
  double association_gate = 0.7;     ///< [m]
  double track_timeout = 0.5;        ///< [s]
  double alpha = 0.5;                ///< position gain of the alpha-beta filter
  double beta = 0.2;                 ///< velocity gain
  std::uint32_t max_points = 2048;
  std::uint32_t max_clusters = 128;
  std::uint32_t max_tracks = 64;
  core::Result<void> validate() const;
};

struct TrackerStats {
  std::uint32_t points = 0;            ///< valid returns used in the last update
  std::uint32_t residual = 0;          ///< of which residual
  std::uint32_t clusters = 0;          ///< accepted clusters
  std::uint32_t tracks = 0;            ///< live tracks
  std::uint64_t dropped_points = 0;    ///< over max_points (cumulative)
  std::uint64_t dropped_clusters = 0;  ///< over max_clusters or no free track (cumulative)
};

class ResidualTracker {
 public:
  explicit ResidualTracker(const TrackerParams& p);

  /// Processes one scan taken at time t by a sensor at `sensor` (map frame)
  /// against the known walls. Returns the confirmed obstacles (valid until
  /// the next update). A scan with t earlier than the previous one resets
  /// the tracks (time went backwards: a replayed log).
  std::span<const core::TrackedObstacle> update(double t, const core::LaserScan& scan,
                                                const core::Pose2& sensor, const core::WallMap& map,
                                                std::span<const core::Circle> exclude = {});

  std::span<const core::TrackedObstacle> obstacles() const { return {out_.data(), nout_}; }
  const TrackerStats& stats() const { return stats_; }
  void reset();

 private:
  struct Cluster {
    core::Vec2 centre;
    double radius;
  };
  struct Track {
    std::uint32_t id;
    core::Vec2 pos, vel;
    double radius;
    double first_seen, last_seen;
    bool updated;
  };
  void collectPoints(const core::LaserScan& scan, const core::Pose2& sensor, const core::WallMap& map,
                     std::span<const core::Circle> exclude);
  void buildClusters(const core::Vec2& sensor_pos);
  void closeCluster(std::size_t first, std::size_t last, const core::Vec2& sensor_pos);
  void associate(double t);
  void publish(double t);

  TrackerParams p_;
  std::vector<core::Vec2> pts_;
  std::vector<std::uint8_t> residual_;
  std::size_t npts_ = 0;
  std::vector<Cluster> clusters_;
  std::size_t nclusters_ = 0;
  std::vector<Track> tracks_;
  std::size_t ntracks_ = 0;
  std::vector<core::TrackedObstacle> out_;
  std::size_t nout_ = 0;
  std::uint32_t next_id_ = 1;
  double last_t_ = -1e300;
  TrackerStats stats_;
};

}  // namespace pecman::perception
