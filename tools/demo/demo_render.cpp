#include "tools/demo/demo_render.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "shared/core/walls_io.hpp"

namespace pecman::demo {
namespace {

struct PoseRow { double t; core::Vec2 p; double yaw; bool king = false; };
struct PedFrame { double t; std::vector<core::Vec2> p; };
struct PlanRow { double t; std::vector<core::Vec2> pts; };
struct WallsRow { double t; std::vector<core::Segment> walls; };
struct Event { double t; int value; };  // king index / latched flag

struct Records {
  core::WallMap truth{core::Box{}};
  std::vector<std::vector<PoseRow>> poses;   // per robot
  std::vector<PedFrame> peds;
  std::vector<std::vector<PlanRow>> plans;   // per robot
  std::vector<WallsRow> known;
  std::vector<Event> king;
  std::vector<std::vector<Event>> latched;   // per robot
  double t_end = 0.0;
};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

int robotIndex(const DemoWorld& w, const std::string& name) {
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    if (w.robots[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void readWorld(const DemoWorld& w, const RunLayout& l, Records& r) {
  r.poses.resize(w.robots.size());
  std::ifstream poses(l.world + "/poses.csv");
  std::string line;
  std::getline(poses, line);
  while (std::getline(poses, line)) {
    const auto c = splitCsv(line);
    if (c.size() < 5) continue;
    const int i = robotIndex(w, c[1]);
    if (i < 0) continue;
    const double t = std::stod(c[0]);
    r.poses[static_cast<std::size_t>(i)].push_back({t, core::Vec2(std::stod(c[2]), std::stod(c[3])), std::stod(c[4])});
    r.t_end = std::max(r.t_end, t);
  }
  std::ifstream peds(l.world + "/pedestrians.csv");
  std::getline(peds, line);
  while (std::getline(peds, line)) {
    const auto c = splitCsv(line);
    if (c.size() < 4) continue;
    const double t = std::stod(c[0]);
    if (r.peds.empty() || r.peds.back().t != t) r.peds.push_back({t, {}});
    r.peds.back().p.emplace_back(std::stod(c[2]), std::stod(c[3]));
  }
}

void readRecorder(const DemoWorld& w, const RunLayout& l, double t0, Records& r) {
  r.plans.resize(w.robots.size());
  r.latched.resize(w.robots.size());
  std::string line;
  std::ifstream plans(l.record + "/plans.jsonl");
  while (std::getline(plans, line)) {
    try {
      const auto j = nlohmann::json::parse(line);
      const int i = robotIndex(w, j["robot"].get<std::string>());
      if (i < 0) continue;
      PlanRow row{j["t"].get<double>() - t0, {}};
      for (const auto& p : j["points"]) row.pts.emplace_back(p[0].get<double>(), p[1].get<double>());
      r.plans[static_cast<std::size_t>(i)].push_back(std::move(row));
    } catch (const std::exception&) {
    }
  }
  std::ifstream walls(l.record + "/walls.jsonl");
  while (std::getline(walls, line)) {
    try {
      const auto j = nlohmann::json::parse(line);
      WallsRow row{j["t"].get<double>() - t0, {}};
      for (const auto& s : j["walls"]) {
        row.walls.push_back({core::Vec2(s[0].get<double>(), s[1].get<double>()), core::Vec2(s[2].get<double>(), s[3].get<double>())});
      }
      r.known.push_back(std::move(row));
    } catch (const std::exception&) {
    }
  }
  std::ifstream coord(l.record + "/coord.csv");
  std::getline(coord, line);
  while (std::getline(coord, line)) {
    const auto c = splitCsv(line);
    if (c.size() >= 4) r.king.push_back({std::stod(c[0]) - t0, std::stoi(c[3])});
  }
  std::ifstream est(l.record + "/estops.csv");
  std::getline(est, line);
  while (std::getline(est, line)) {
    const auto c = splitCsv(line);
    if (c.size() < 4) continue;
    const int i = robotIndex(w, c[1]);
    if (i >= 0) r.latched[static_cast<std::size_t>(i)].push_back({std::stod(c[0]) - t0, std::stoi(c[3])});
  }
}

/// Last element with t <= at (nullptr if none).
template <class T>
const T* at(const std::vector<T>& v, double t) {
  auto it = std::upper_bound(v.begin(), v.end(), t, [](double x, const T& e) { return x < e.t; });
  return it == v.begin() ? nullptr : &*(it - 1);
}

const cv::Scalar kColors[] = {{200, 90, 30}, {40, 160, 40}, {40, 40, 210}, {160, 60, 160},
                              {30, 150, 200}, {120, 120, 0}, {0, 100, 200}, {90, 90, 90}};

class Canvas {
 public:
  Canvas(const core::Box& b, int max_px) : b_(b) {
    scale_ = (max_px - 2 * kMargin) / std::max(b.width(), b.height());
    size_ = cv::Size(static_cast<int>(b.width() * scale_) + 2 * kMargin, static_cast<int>(b.height() * scale_) + 2 * kMargin + kLegend);
  }
  cv::Point px(const core::Vec2& p) const {
    return {static_cast<int>(std::lround(kMargin + (p.x() - b_.min.x()) * scale_)),
            static_cast<int>(std::lround(kMargin + (b_.max.y() - p.y()) * scale_))};
  }
  int len(double m) const { return std::max(1, static_cast<int>(std::lround(m * scale_))); }
  cv::Size size() const { return size_; }
  int legendTop() const { return size_.height - kLegend; }

 private:
  static constexpr int kMargin = 16, kLegend = 54;
  core::Box b_;
  double scale_ = 1.0;
  cv::Size size_;
};

void drawFrame(cv::Mat& img, const Canvas& cv_, const DemoWorld& w, const Records& r, double t, bool whole_run) {
  img.setTo(cv::Scalar(255, 255, 255));
  for (const core::Segment& s : r.truth.walls()) cv::line(img, cv_.px(s.a), cv_.px(s.b), {190, 190, 190}, 1, cv::LINE_AA);
  if (const WallsRow* k = at(r.known, t)) {
    for (const core::Segment& s : k->walls) cv::line(img, cv_.px(s.a), cv_.px(s.b), {0, 0, 0}, 2, cv::LINE_AA);
  }
  const Event* king = at(r.king, t);
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    const cv::Scalar col = kColors[i % 8];
    const cv::Scalar trail = 0.45 * col + 0.55 * cv::Scalar(255, 255, 255);  // driven: light, 2 px
    const auto& ps = r.poses[i];
    // Trail; segments driven while this robot was the King underlaid in gold.
    const std::size_t stride = whole_run ? 1 : 3;  // 0.1 s rows; the animation draws every third
    for (std::size_t k = stride, prev = 0; k < ps.size() && ps[k].t <= t; prev = k, k += stride) {
      if (ps[k].king) cv::line(img, cv_.px(ps[prev].p), cv_.px(ps[k].p), {0, 200, 255}, 5, cv::LINE_AA);
      cv::line(img, cv_.px(ps[prev].p), cv_.px(ps[k].p), trail, 2, cv::LINE_AA);
    }
    const core::Vec2 g = w.robots[i].goal;
    cv::drawMarker(img, cv_.px(g), col, cv::MARKER_TILTED_CROSS, cv_.len(0.8), 2);
    if (const PlanRow* pl = at(r.plans[i], t)) {
      for (std::size_t k = 1; k < pl->pts.size(); ++k) cv::line(img, cv_.px(pl->pts[k - 1]), cv_.px(pl->pts[k]), col, 1, cv::LINE_AA);
      for (const core::Vec2& q : pl->pts) cv::circle(img, cv_.px(q), 1, col, -1);
    }
    const PoseRow* p = at(ps, t);
    if (!p) continue;
    if (king && king->value == static_cast<int>(i)) cv::circle(img, cv_.px(p->p), cv_.len(0.5) + 5, {0, 200, 255}, 3, cv::LINE_AA);
    cv::circle(img, cv_.px(p->p), cv_.len(0.5), col, -1, cv::LINE_AA);
    const core::Vec2 head = p->p + 0.5 * core::Vec2(std::cos(p->yaw), std::sin(p->yaw));
    cv::line(img, cv_.px(p->p), cv_.px(head), {255, 255, 255}, 2, cv::LINE_AA);
    const Event* e = at(r.latched[i], t);
    if (e && e->value && !whole_run) cv::circle(img, cv_.px(p->p), cv_.len(0.5) + 2, {0, 0, 255}, 2, cv::LINE_AA);
    cv::putText(img, std::to_string(i + 1), cv_.px(p->p) + cv::Point(cv_.len(0.5), -cv_.len(0.5)), cv::FONT_HERSHEY_SIMPLEX, 0.5, col, 1, cv::LINE_AA);
  }
  if (const PedFrame* pf = at(r.peds, t)) {
    for (const core::Vec2& q : pf->p) cv::circle(img, cv_.px(q), cv_.len(0.3), {0, 140, 255}, -1, cv::LINE_AA);
  }
  const int y = cv_.legendTop();
  char buf[200];
  std::snprintf(buf, sizeof buf, "t = %6.1f s   King: %s", t,
                king && king->value >= 0 && static_cast<std::size_t>(king->value) < w.robots.size()
                    ? w.robots[static_cast<std::size_t>(king->value)].name.c_str() : "none");
  cv::putText(img, buf, {10, y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(img, "grey: true walls  black: known to central  orange: pedestrians  X: goals  light: driven  dotted: plan  gold: King",
              {10, y + 40}, cv::FONT_HERSHEY_SIMPLEX, 0.38, {60, 60, 60}, 1, cv::LINE_AA);
}

}  // namespace

core::Result<void> renderRun(const DemoOptions& o, const DemoWorld& w, const RunLayout& l) {
  Records r;
  auto truth = core::loadWallsFile(l.world + "/walls.txt");
  if (!truth) return core::makeError("render: " + truth.error().message);
  r.truth = std::move(*truth);
  double t0 = 0.0;
  {
    std::ifstream in(l.world + "/world-summary.json");
    try {
      t0 = nlohmann::json::parse(in).value("start_realtime_s", 0.0);
    } catch (const std::exception&) {
      return core::makeError("render: no readable " + l.world + "/world-summary.json");
    }
  }
  readWorld(w, l, r);
  readRecorder(w, l, t0, r);
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    for (PoseRow& p : r.poses[i]) {
      const Event* kg = at(r.king, p.t);
      p.king = kg && kg->value == static_cast<int>(i);
    }
  }
  if (r.t_end <= 0.0) return core::makeError("render: no poses in " + l.world + "/poses.csv");
  const Canvas canvas(r.truth.bounds(), 860);
  cv::Mat img(canvas.size(), CV_8UC3);
  drawFrame(img, canvas, w, r, r.t_end, true);
  if (!cv::imwrite(l.out + "/demo.png", img)) return core::makeError("render: cannot write " + l.out + "/demo.png");
  cv::VideoWriter vw;
  std::string path = l.out + "/demo.mp4";
  vw.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), o.video_fps, canvas.size());
  if (!vw.isOpened()) {
    path = l.out + "/demo.avi";
    vw.open(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o.video_fps, canvas.size());
  }
  if (!vw.isOpened()) return core::makeError("render: OpenCV cannot open a video writer (mp4v or MJPG)");
  for (double t = 0.0; t <= r.t_end + 1e-9; t += o.frame_period) {
    drawFrame(img, canvas, w, r, t, false);
    vw.write(img);
  }
  vw.release();
  // Read the animation back: it must decode, and its middle frame is kept
  // as OUT/demo-mid.png (a snapshot with plans, King and e-stops mid-run).
  cv::VideoCapture cap(path);
  const double frames = cap.isOpened() ? cap.get(cv::CAP_PROP_FRAME_COUNT) : 0.0;
  if (frames < 1.0) return core::makeError("render: " + path + " does not decode");
  cap.set(cv::CAP_PROP_POS_FRAMES, std::floor(frames / 2.0));
  cv::Mat mid;
  if (cap.read(mid) && !mid.empty()) cv::imwrite(l.out + "/demo-mid.png", mid);
  return {};
}

}  // namespace pecman::demo
