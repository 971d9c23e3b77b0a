#include "tools/sim/render/render.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>

namespace pecman::sim {
namespace {

using core::Vec2;

// Agent colours (BGR), distinguishable and printable.
const cv::Scalar kAgent[] = {{200, 90, 30}, {40, 40, 220}, {40, 160, 40}, {170, 60, 170},
                             {0, 150, 230}, {140, 140, 0}};
cv::Scalar agentColour(std::size_t i) { return kAgent[i % 6]; }
cv::Scalar light(const cv::Scalar& c) { return (c + cv::Scalar(255, 255, 255) * 2) / 3; }

struct Canvas {
  Canvas(const core::Box& b, int max_px) : box(b) {
    scale = max_px / std::max(b.width(), b.height());
    img = cv::Mat(static_cast<int>(b.height() * scale) + 1, static_cast<int>(b.width() * scale) + 1,
                  CV_8UC3, cv::Scalar(255, 255, 255));
  }
  cv::Point px(const Vec2& p) const {
    return cv::Point(static_cast<int>((p.x() - box.min.x()) * scale),
                     static_cast<int>((box.max.y() - p.y()) * scale));  // y up
  }
  int len(double m) const { return std::max(1, static_cast<int>(m * scale)); }
  void line(const Vec2& a, const Vec2& b, const cv::Scalar& c, int w = 1) {
    cv::line(img, px(a), px(b), c, w, cv::LINE_AA);
  }
  core::Box box;
  double scale;
  cv::Mat img;
};

void drawScenario(Canvas& cv_, const Scenario& s) {
  for (const core::Segment& w : s.walls.walls()) cv_.line(w.a, w.b, cv::Scalar(0, 0, 0), 2);
  for (std::size_t i = 0; i < s.starts.size(); ++i) {
    cv::circle(cv_.img, cv_.px(s.starts[i]), cv_.len(0.5) + 2, agentColour(i), -1, cv::LINE_AA);
    const cv::Point g = cv_.px(s.goals[i]);
    const int d = cv_.len(0.6) + 3;
    cv::line(cv_.img, g + cv::Point(-d, -d), g + cv::Point(d, d), agentColour(i), 2, cv::LINE_AA);
    cv::line(cv_.img, g + cv::Point(-d, d), g + cv::Point(d, -d), agentColour(i), 2, cv::LINE_AA);
  }
}

cv::Mat drawFrame(const Simulation& sim, const RenderOptions& opt) {
  const Scenario& s = sim.scenario();
  Canvas c(s.walls.bounds(), opt.max_pixels);
  // Unknown walls light grey; walls any agent knows black (drawn later).
  for (const core::Segment& w : s.walls.walls()) c.line(w.a, w.b, cv::Scalar(200, 200, 200), 2);
  for (std::size_t i = 0; i < sim.agentCount(); ++i) {
    const planner::Planner& p = sim.planner(i);
    if (opt.trees) {
      const planner::Tree& t = p.tree();
      const cv::Scalar tc = light(light(agentColour(i)));
      for (planner::NodeId n = 0; n < static_cast<planner::NodeId>(t.slotCount()); ++n) {
        if (t.alive(n) && t.inMain(n) && t.parent(n) != planner::kNoNode) c.line(t.pos(n), t.pos(t.parent(n)), tc);
      }
    }
  }
  for (std::size_t i = 0; i < sim.agentCount(); ++i) {
    for (const core::Segment& w : sim.planner(i).map().walls()) c.line(w.a, w.b, cv::Scalar(0, 0, 0), 2);
  }
  for (std::size_t i = 0; i < sim.agentCount(); ++i) {
    const cv::Scalar col = agentColour(i);
    if (opt.lidar) {
      for (const Vec2& h : sim.lidarHits(i)) cv::circle(c.img, c.px(h), 1, light(col), -1);
    }
    const auto& pts = sim.planner(i).currentPath().points;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) c.line(pts[k], pts[k + 1], col, 2);
    const Vec2 g = sim.scenario().goals[i];
    const int d = c.len(0.6) + 3;
    cv::line(c.img, c.px(g) + cv::Point(-d, -d), c.px(g) + cv::Point(d, d), col, 2, cv::LINE_AA);
    cv::line(c.img, c.px(g) + cv::Point(-d, d), c.px(g) + cv::Point(d, -d), col, 2, cv::LINE_AA);
  }
  for (const Pedestrian& p : sim.pedestrians()) {
    cv::circle(c.img, c.px(p.pos), c.len(sim.config().ped_radius) + 1, cv::Scalar(0, 140, 255), -1, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < sim.agentCount(); ++i) {
    const cv::Point at = c.px(sim.agentPos(i));
    cv::circle(c.img, at, c.len(sim.config().robot_radius) + 2, agentColour(i), -1, cv::LINE_AA);
    if (sim.command(i).mode == core::CoordMode::kKing) {
      cv::circle(c.img, at, c.len(sim.config().robot_radius) + 6, cv::Scalar(0, 200, 255), 2, cv::LINE_AA);
    }
  }
  char text[160];
  std::snprintf(text, sizeof text, "%s  t = %.1f s", opt.title.c_str(), sim.time());
  cv::putText(c.img, text, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  return c.img;
}

}  // namespace

core::Result<void> writeFramePng(const Simulation& sim, const std::string& path,
                                 const RenderOptions& opt) {
  try {
    if (!cv::imwrite(path, drawFrame(sim, opt))) return core::makeError(path + ": cannot write PNG");
  } catch (const cv::Exception& e) {
    return core::makeError(path + ": " + e.what());
  }
  return {};
}

core::Result<void> writeScenarioPng(const Scenario& s, const std::string& path, int max_pixels) {
  Canvas c(s.walls.bounds(), max_pixels);
  drawScenario(c, s);
  cv::putText(c.img, s.name + " (" + std::to_string(s.walls.size()) + " walls)", cv::Point(8, 20),
              cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  try {
    if (!cv::imwrite(path, c.img)) return core::makeError(path + ": cannot write PNG");
  } catch (const cv::Exception& e) {
    return core::makeError(path + ": " + e.what());
  }
  return {};
}

struct Animation::Impl {
  cv::VideoWriter writer;
  RenderOptions opt;
  std::string path;
};

Animation::Animation() : impl_(std::make_unique<Impl>()) {}
Animation::~Animation() = default;

core::Result<void> Animation::open(const std::string& path, const Simulation& sim, double fps,
                                   const RenderOptions& opt) {
  impl_->opt = opt;
  impl_->path = path;
  const cv::Mat first = drawFrame(sim, opt);
  impl_->writer.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
                     cv::Size(first.cols, first.rows));
  if (!impl_->writer.isOpened()) return core::makeError(path + ": cannot open the MP4 writer");
  impl_->writer.write(first);
  return {};
}

void Animation::add(const Simulation& sim) {
  if (impl_->writer.isOpened()) impl_->writer.write(drawFrame(sim, impl_->opt));
}

core::Result<void> Animation::close() {
  if (!impl_->writer.isOpened()) return core::makeError(impl_->path + ": animation was not open");
  impl_->writer.release();
  return {};
}

}  // namespace pecman::sim
