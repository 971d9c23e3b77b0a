// Pictures of a demo run from what the processes recorded: pecman-world's
// --record files (true walls, true robot and pedestrian positions, in sim
// time) and the launcher's DDS records (plans, the central's known walls,
// King, e-stops; CLOCK_REALTIME, moved to sim time with world-summary.json
// start_realtime_s). Writes OUT/demo.png (the whole run) and OUT/demo.mp4
// (OpenCV VideoWriter, MPEG-4; OUT/demo.avi with MJPG if that fails), read
// back to check it decodes; its middle frame is OUT/demo-mid.png.
#pragma once

#include "shared/core/result.hpp"
#include "tools/demo/demo_config.hpp"

namespace pecman::demo {

core::Result<void> renderRun(const DemoOptions& o, const DemoWorld& w, const RunLayout& l);

}  // namespace pecman::demo
