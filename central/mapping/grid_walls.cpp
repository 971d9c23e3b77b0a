#include "central/mapping/grid_walls.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <sstream>

#include "central/mapping/polyline.hpp"
#include "central/mapping/wall_cells.hpp"
#include "central/mapping/wall_diff.hpp"

namespace pecman::mapping {
namespace {

bool finitePose(const core::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

core::Error gridError(const std::string& what) {
  return core::Error{"occupancy grid: " + what};
}

std::optional<core::Error> checkGrid(const core::OccupancyGrid& g) {
  if (g.width == 0 || g.height == 0) return gridError("expected width and height > 0");
  if (std::uint64_t{g.width} * g.height > kMaxGridCells) {
    return gridError("expected at most " + std::to_string(kMaxGridCells) + " cells, got " +
                     std::to_string(g.width) + " x " + std::to_string(g.height));
  }
  if (g.data.size() != std::size_t{g.width} * g.height) {
    return gridError(
        "expected width * height = " + std::to_string(std::size_t{g.width} * g.height) +
        " values, got " + std::to_string(g.data.size()));
  }
  if (!std::isfinite(g.resolution) || !(g.resolution > 0.0)) {
    return gridError("expected a finite resolution > 0 m/cell");
  }
  if (!finitePose(g.origin)) return gridError("expected a finite origin pose");
  const double extent = std::max(g.width, g.height) * g.resolution;
  if (std::abs(g.origin.x) + std::abs(g.origin.y) + 2.0 * extent > 1e7) {
    return gridError("origin and extent beyond 1e7 m");
  }
  return std::nullopt;
}

// Contour points are cell indices; this maps them into the planning frame.
class CellToFrame {
 public:
  CellToFrame(const core::OccupancyGrid& g, const core::Pose2& transform)
      : pose_(transform.compose(g.origin)), res_(g.resolution) {}
  core::Vec2 operator()(double x, double y) const {
    return pose_.apply(core::Vec2((x + 0.5) * res_, (y + 0.5) * res_));
  }
  core::Vec2 corner(double x, double y) const {
    return pose_.apply(core::Vec2(x * res_, y * res_));
  }

 private:
  core::Pose2 pose_;
  double res_;
};

core::Box gridBounds(const core::OccupancyGrid& g, const CellToFrame& f) {
  const double w = g.width, h = g.height;
  core::Box b{f.corner(0, 0), f.corner(0, 0)};
  for (const core::Vec2& c : {f.corner(w, 0), f.corner(0, h), f.corner(w, h)}) {
    b.min = b.min.cwiseMin(c);
    b.max = b.max.cwiseMax(c);
  }
  return b;
}

// Steps 2-3 on the region of interest; appends segments in CELL coordinates
// (cell (x, y)'s centre is (x, y)). All geometry is done in cells and moved
// into the planning frame at the end, so the result does not depend on the
// origin or transform beyond that final rigid motion.
void traceWalls(cv::Mat roi, cv::Point offset, cv::Size grid, const ExtractParams& p,
                double eps_cells, double res, ExtractedWalls& out) {
  const core::Vec2 lo(0.0, 0.0), hi(grid.width - 1, grid.height - 1);
  if (p.closing_cells > 0) {
    // Closing the walls; with unknown_is_wall the mask is free space, so the
    // same effect is an opening of it.
    const int k = 2 * p.closing_cells + 1;
    cv::morphologyEx(roi, roi, p.unknown_is_wall ? cv::MORPH_OPEN : cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, {k, k}), cv::Point(-1, -1), 1,
                     cv::BORDER_CONSTANT, cv::Scalar(0));
  }
  if (p.thin) cv::ximgproc::thinning(roi, roi, cv::ximgproc::THINNING_ZHANGSUEN);
  out.stats.mask_cells = static_cast<std::uint64_t>(cv::countNonZero(roi));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(roi, contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE, offset);
  const double min_cells = p.min_segment_length / res;
  std::vector<core::Vec2> pts;
  for (const auto& c : contours) {
    if (min_cells > 0.0) {
      const cv::Rect r = cv::boundingRect(c);
      // Extent between the outermost cell centres.
      if (std::hypot(r.width - 1, r.height - 1) < min_cells) continue;
    }
    ++out.stats.contours;
    pts.clear();
    for (const cv::Point& q : c) pts.emplace_back(q.x, q.y);
    std::vector<core::Vec2> poly = simplifyClosed(pts, eps_cells, p.refit);
    for (core::Vec2& v : poly) v = v.cwiseMax(lo).cwiseMin(hi);  // refit may leave the grid
    const std::size_t n = poly.size();
    auto seg = [&](std::size_t i, std::size_t j) {
      out.segments.push_back(core::Segment{poly[i], poly[j]});
    };
    if (n == 1) {  // a speckle: one cell wide, so that a LiDAR ray can hit it
      out.segments.push_back(core::Segment{poly[0] - core::Vec2(0.5, 0.0), poly[0] + core::Vec2(0.5, 0.0)});
    }
    if (n == 2) seg(0, 1);
    if (n >= 3) {
      for (std::size_t i = 0; i < n; ++i) seg(i, (i + 1) % n);
    }
  }
  out.stats.raw_segments = out.segments.size();
}

}  // namespace

core::Result<void> ExtractParams::validate() const {
  auto fail = [](const std::string& what) { return core::makeError("wall extraction: " + what); };
  if (!std::isfinite(tolerance)) return fail("tolerance: expected a finite number of metres");
  if (!std::isfinite(min_segment_length) || min_segment_length < 0.0) {
    return fail("min_segment_length: expected a finite value >= 0 m");
  }
  if (!std::isfinite(occupied_above) || !std::isfinite(free_below) || occupied_above < 0.0 ||
      occupied_above > 100.0 || free_below < 0.0 || free_below > 100.0) {
    return fail("occupied_above / free_below: expected values in [0, 100]");
  }
  if (free_below > occupied_above + 1.0) {
    return fail("free_below: expected at most occupied_above + 1 (free cells cannot be occupied)");
  }
  if (closing_cells < 0 || closing_cells > 50) return fail("closing_cells: expected 0..50");
  if (thin && unknown_is_wall) {
    return fail("thin: not available with unknown_is_wall (walls are the free-space boundary)");
  }
  if (!std::isfinite(max_angle) || max_angle < 0.0 || max_angle > M_PI / 2.0) {
    return fail("max_angle: expected a value in [0, pi/2] rad");
  }
  if (!finitePose(transform)) return fail("transform: expected a finite x, y, yaw");
  if (std::abs(transform.x) > 1e6 || std::abs(transform.y) > 1e6) {
    return fail("transform: expected |x|, |y| <= 1e6 m");
  }
  return {};
}

core::Vec2 cellCentre(const core::OccupancyGrid& grid, const core::Pose2& transform, double x,
                      double y) {
  return CellToFrame(grid, transform)(x, y);
}

core::Result<ExtractedWalls> extractWalls(const core::OccupancyGrid& grid,
                                          const ExtractParams& params) {
  if (auto bad = checkGrid(grid)) return *bad;
  if (auto v = params.validate(); !v) return v.error();
  const double tol = params.tolerance > 0.0 ? params.tolerance : 1.5 * grid.resolution;
  const CellToFrame frame(grid, params.transform);
  ExtractedWalls out;
  out.bounds = gridBounds(grid, frame);

  // Default: trace the wall cells. unknown_is_wall: trace the boundary of
  // free space instead (one closed outline per boundary, no duplicate faces
  // to remove, so outlines stay closed).
  cv::Mat mask(static_cast<int>(grid.height), static_cast<int>(grid.width), CV_8UC1);
  const CellBox box = params.unknown_is_wall
                          ? fillFreeMask(grid, params, mask.ptr<std::uint8_t>(0))
                          : fillWallMask(grid, params, mask.ptr<std::uint8_t>(0));
  if (box.empty()) return out;
  // Work on the mask's bounding box, padded for the morphology.
  const int pad = params.closing_cells + 1;
  const cv::Rect rect(
      cv::Point(std::max(0, box.x0 - pad), std::max(0, box.y0 - pad)),
      cv::Point(std::min(mask.cols, box.x1 + pad), std::min(mask.rows, box.y1 + pad)));
  try {
    traceWalls(mask(rect), rect.tl(), mask.size(), params, tol / grid.resolution, grid.resolution,
               out);
  } catch (const cv::Exception& e) {
    return core::makeError(std::string("wall extraction: OpenCV failed: ") + e.what());
  }
  // Duplicates (in cells): faces of thin walls within the tolerance; for the
  // free-space outline only the two sides of one-cell-wide free strips.
  const double dedupe =
      params.unknown_is_wall ? std::min(0.75, tol / grid.resolution) : tol / grid.resolution;
  DiffParams dp = DiffParams::withTolerance(dedupe);
  dp.max_angle = params.max_angle;
  dp.min_length = 1.0;
  out.segments = dedupeWalls(out.segments, dp);
  for (core::Segment& s : out.segments) {
    s = core::Segment{frame(s.a.x(), s.a.y()), frame(s.b.x(), s.b.y())};
  }
  return out;
}

core::Result<core::WallMap> toWallMap(const ExtractedWalls& walls, double cell_size) {
  if (!core::isFinite(walls.bounds.min) || !core::isFinite(walls.bounds.max) ||
      !(walls.bounds.width() > 0.0) || !(walls.bounds.height() > 0.0)) {
    return core::makeError("walls: expected finite bounds with positive width and height");
  }
  core::WallMap map(walls.bounds, cell_size);
  for (std::size_t i = 0; i < walls.segments.size(); ++i) {
    auto r = map.addWall(walls.segments[i]);
    if (!r) return core::makeError("wall " + std::to_string(i + 1) + ": " + r.error().message);
  }
  return map;
}

}  // namespace pecman::mapping
