// Rendering of corridor trials (OpenCV): the 8-panel time-stamped snapshot
// figure in the style of PECMAN Fig. 5 and an animation of the whole trial.
//
// Drawing: walls black; each agent a disc of its colour with its index, its
// goal a cross of the same colour, its last trail_s seconds as a trail. The
// King wears a gold ring; a fleeing agent shows an arrow towards its flee
// target; a pushed or scattered agent a red ring; a holding agent a grey
// square; parked agents (at their goals) are drawn pale.
#pragma once

#include <string>
#include <vector>

#include "shared/core/result.hpp"
#include "tools/sim/corridor/corridor_trial.hpp"

namespace pecman::sim::corridor {

struct RenderStyle {
  double px_per_m = 32.0;
  int panels = 8;
  int columns = 4;
  double trail_s = 2.5;   ///< [s]
  int video_fps = 20;     ///< frames per second of the animation
  int video_stride = 1;   ///< record frames per video frame (1 = real time at 20 fps, dt 0.05)
};

/// Which frames the snapshot figure shows: with two or more King reigns, the
/// first half of the panels spread over the first reign and the rest over
/// the second (as in Fig. 5); otherwise spread evenly over the trial. Pure.
std::vector<std::size_t> snapshotFrames(const std::vector<Frame>& frames, int panels);

/// Writes the snapshot figure as PNG.
core::Result<void> writeSnapshotFigure(const CorridorTrial& trial, double radius,
                                       const std::string& title, const std::string& png_path,
                                       const RenderStyle& style = {});

/// Writes the animation: `base` + ".mp4" (MPEG-4 via cv::VideoWriter), or
/// `base` + ".avi" (Motion-JPEG) if no MP4 encoder is available. Returns the
/// path written.
core::Result<std::string> writeAnimation(const CorridorTrial& trial, double radius,
                                         const std::string& title, const std::string& base,
                                         const RenderStyle& style = {});

}  // namespace pecman::sim::corridor
