// Rendering of simulator state with OpenCV: PNG frames and MP4 animations.
// (Kept out of pecman::sim so the simulator itself needs no OpenCV.)
#pragma once

#include <memory>
#include <string>

#include "tools/sim/simulation.hpp"

namespace pecman::sim {

struct RenderOptions {
  int max_pixels = 900;       ///< the longer image side [px]
  bool trees = true;          ///< draw each agent's tree (main tree edges)
  bool lidar = true;          ///< draw the last scan's hit points
  std::string title;          ///< drawn top-left, with the time
};

/// Writes the current state as a PNG. Returns false (and why) on failure.
core::Result<void> writeFramePng(const Simulation& sim, const std::string& path,
                                 const RenderOptions& opt = {});
/// A scenario alone (walls, starts, goals), e.g. for a picture of a Table I floor plan.
core::Result<void> writeScenarioPng(const Scenario& s, const std::string& path, int max_pixels = 600);

/// MP4 animation: call add() for every frame to include.
class Animation {
 public:
  Animation();
  ~Animation();
  /// Opens `path` (the frame size comes from the simulation's map).
  core::Result<void> open(const std::string& path, const Simulation& sim, double fps,
                          const RenderOptions& opt);
  void add(const Simulation& sim);
  core::Result<void> close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pecman::sim
