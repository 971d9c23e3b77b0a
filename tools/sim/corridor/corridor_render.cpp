#include "tools/sim/corridor/corridor_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace pecman::sim::corridor {

namespace {

constexpr int kHeader = 34;   // panel title band [px]
constexpr int kMargin = 10;   // [px]

// Agent colours (BGR): light blue, purple, yellow, green, pink, orange, brown,
// teal (red is kept for the "pushed" ring).
const cv::Scalar kColours[] = {{235, 190, 110}, {190, 70, 150}, {0, 200, 245}, {70, 170, 50},
                               {180, 105, 255}, {0, 130, 250},  {40, 90, 140}, {160, 160, 0}};
cv::Scalar colour(std::size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; }
cv::Scalar pale(const cv::Scalar& c) {
  return cv::Scalar(255 - (255 - c[0]) * 0.35, 255 - (255 - c[1]) * 0.35, 255 - (255 - c[2]) * 0.35);
}

struct Canvas {
  double px;
  double height_m;
  cv::Point at(const core::Vec2& p) const {
    return cv::Point(kMargin + static_cast<int>(std::lround(p.x() * px)),
                     kHeader + static_cast<int>(std::lround((height_m - p.y()) * px)));
  }
  int len(double m) const { return std::max(1, static_cast<int>(std::lround(m * px))); }
};

cv::Size panelSize(const Scenario& s, double px) {
  const core::Box& b = s.walls.bounds();
  int w = 2 * kMargin + static_cast<int>(std::ceil(b.width() * px));
  int h = kHeader + kMargin + static_cast<int>(std::ceil(b.height() * px));
  return cv::Size(w + (w & 1), h + (h & 1));  // even sizes for video encoders
}

void drawAgents(cv::Mat& img, const Canvas& cv_, const Frame& f, double radius) {
  const std::size_t n = f.pos.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point c = cv_.at(f.pos[i]);
    const int r = cv_.len(radius);
    cv::circle(img, c, r, f.active[i] ? colour(i) : pale(colour(i)), cv::FILLED, cv::LINE_AA);
    cv::circle(img, c, r, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    if (f.active[i]) {
      switch (f.mode[i]) {
        case core::CoordMode::kKing:
          cv::circle(img, c, r + 4, cv::Scalar(0, 175, 255), 3, cv::LINE_AA);
          break;
        case core::CoordMode::kPushed:
          cv::circle(img, c, r + 3, cv::Scalar(0, 0, 230), 2, cv::LINE_AA);
          break;
        case core::CoordMode::kFlee: {
          core::Vec2 d = f.target[i] - f.pos[i];
          if (d.norm() > 1.0) d = d.normalized();
          cv::arrowedLine(img, c, cv_.at(f.pos[i] + d * 1.2), cv::Scalar(30, 30, 30), 2, cv::LINE_AA,
                          0, 0.3);
          break;
        }
        case core::CoordMode::kHold:
          cv::rectangle(img, c - cv::Point(3, 3), c + cv::Point(3, 3), cv::Scalar(90, 90, 90),
                        cv::FILLED);
          break;
        case core::CoordMode::kFollow: break;
      }
    }
    cv::putText(img, std::to_string(i), c + cv::Point(-5, -r - 6), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
}

void drawPanel(cv::Mat& img, const CorridorTrial& tr, std::size_t fi, double radius,
               const std::string& title, const RenderStyle& st) {
  const Scenario& s = tr.scenario;
  const Frame& f = tr.frames[fi];
  const Canvas cv_{st.px_per_m, s.walls.bounds().height()};
  img.setTo(cv::Scalar(255, 255, 255));
  for (const core::Segment& w : s.walls.walls()) {
    cv::line(img, cv_.at(w.a), cv_.at(w.b), cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  }
  const std::size_t n = f.pos.size();
  for (std::size_t i = 0; i < n && i < s.goals.size(); ++i) {
    const cv::Point g = cv_.at(s.goals[i]);
    const int k = cv_.len(0.25);
    cv::line(img, g - cv::Point(k, k), g + cv::Point(k, k), colour(i), 2, cv::LINE_AA);
    cv::line(img, g - cv::Point(k, -k), g + cv::Point(k, -k), colour(i), 2, cv::LINE_AA);
  }
  // Trails.
  const double dt = tr.frames.size() > 1 ? tr.frames[1].t - tr.frames[0].t : 0.05;
  const std::size_t back = static_cast<std::size_t>(st.trail_s / std::max(dt, 1e-3));
  const std::size_t first = fi > back ? fi - back : 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = first; k + 1 <= fi; ++k) {
      cv::line(img, cv_.at(tr.frames[k].pos[i]), cv_.at(tr.frames[k + 1].pos[i]), pale(colour(i)), 2,
               cv::LINE_AA);
    }
  }
  drawAgents(img, cv_, f, radius);
  char text[160];
  if (f.king >= 0) {
    std::snprintf(text, sizeof(text), "%s  t = %.2f s   King: agent %d", title.c_str(), f.t, f.king);
  } else {
    std::snprintf(text, sizeof(text), "%s  t = %.2f s", title.c_str(), f.t);
  }
  cv::putText(img, text, cv::Point(kMargin, 23), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  if (f.king >= 0) {
    cv::circle(img, cv::Point(img.cols - 22, 17), 9, colour(static_cast<std::size_t>(f.king)),
               cv::FILLED, cv::LINE_AA);
    cv::circle(img, cv::Point(img.cols - 22, 17), 12, cv::Scalar(0, 175, 255), 3, cv::LINE_AA);
  }
}

}  // namespace

std::vector<std::size_t> snapshotFrames(const std::vector<Frame>& frames, int panels) {
  std::vector<std::size_t> out;
  if (frames.empty() || panels <= 0) return out;
  // King reigns: maximal runs of frames with the same King (>= 0).
  std::vector<std::pair<std::size_t, std::size_t>> reigns;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].king < 0) continue;
    if (reigns.empty() || frames[i - 1].king != frames[i].king || reigns.back().second + 1 != i) {
      reigns.emplace_back(i, i);
    } else {
      reigns.back().second = i;
    }
  }
  auto spread = [&](std::size_t a, std::size_t b, int k) {
    for (int j = 0; j < k; ++j) {
      const double u = k == 1 ? 0.0 : static_cast<double>(j) / (k - 1);
      out.push_back(a + static_cast<std::size_t>(std::lround(u * static_cast<double>(b - a))));
    }
  };
  if (reigns.size() >= 2 && panels >= 2) {
    const int first = panels / 2;
    spread(reigns[0].first, reigns[0].second, first);
    spread(reigns[1].first, reigns[1].second, panels - first);
  } else {
    spread(0, frames.size() - 1, panels);
  }
  return out;
}

core::Result<void> writeSnapshotFigure(const CorridorTrial& trial, double radius,
                                       const std::string& title, const std::string& png_path,
                                       const RenderStyle& style) {
  if (trial.frames.empty()) return core::makeError("render: the trial has no recorded frames");
  const std::vector<std::size_t> idx = snapshotFrames(trial.frames, style.panels);
  const cv::Size ps = panelSize(trial.scenario, style.px_per_m);
  const int cols = std::max(1, style.columns);
  const int rows = (static_cast<int>(idx.size()) + cols - 1) / cols;
  const int legend_px = 30;
  cv::Mat fig(rows * ps.height + legend_px, cols * ps.width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat panel(ps, CV_8UC3);
  for (std::size_t k = 0; k < idx.size(); ++k) {
    char label[128];
    std::snprintf(label, sizeof(label), "(%zu) %s", k + 1, title.c_str());
    drawPanel(panel, trial, idx[k], radius, label, style);
    const int c = static_cast<int>(k) % cols, r = static_cast<int>(k) / cols;
    panel.copyTo(fig(cv::Rect(c * ps.width, r * ps.height, ps.width, ps.height)));
    cv::rectangle(fig, cv::Rect(c * ps.width, r * ps.height, ps.width, ps.height),
                  cv::Scalar(200, 200, 200), 1);
  }
  const bool king = std::any_of(trial.frames.begin(), trial.frames.end(),
                               [](const Frame& f) { return f.king >= 0; });
  const char* legend = king ? "gold ring: King   arrow: flee   red ring: pushed/scattered   "
                              "grey square: hold   cross: goal   pale: arrived"
                            : "arrow: commanded velocity (ORCA)   grey square: stopped   "
                              "cross: goal   pale: arrived";
  cv::putText(fig, legend,
              cv::Point(kMargin, rows * ps.height + 21), cv::FONT_HERSHEY_SIMPLEX, 0.55,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  try {
    if (!cv::imwrite(png_path, fig)) return core::makeError("render: cannot write " + png_path);
  } catch (const cv::Exception& e) {
    return core::makeError("render: cannot write " + png_path + ": " + e.what());
  }
  return {};
}

core::Result<std::string> writeAnimation(const CorridorTrial& trial, double radius,
                                         const std::string& title, const std::string& base,
                                         const RenderStyle& style) {
  if (trial.frames.empty()) return core::makeError("render: the trial has no recorded frames");
  const cv::Size ps = panelSize(trial.scenario, style.px_per_m);
  cv::VideoWriter vw;
  std::string path = base + ".mp4";
  try {
    vw.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), style.video_fps, ps);
    if (!vw.isOpened()) {
      path = base + ".avi";
      vw.open(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), style.video_fps, ps);
    }
  } catch (const cv::Exception& e) {
    return core::makeError("render: cannot open a video writer for " + base + ": " + e.what());
  }
  if (!vw.isOpened()) return core::makeError("render: no video encoder for " + base + ".mp4/.avi");
  cv::Mat panel(ps, CV_8UC3);
  const std::size_t stride = static_cast<std::size_t>(std::max(1, style.video_stride));
  for (std::size_t i = 0; i < trial.frames.size(); i += stride) {
    drawPanel(panel, trial, i, radius, title, style);
    vw.write(panel);
  }
  vw.release();
  return path;
}

}  // namespace pecman::sim::corridor
