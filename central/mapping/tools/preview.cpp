#include "central/mapping/tools/preview.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace pecman::mapping::tools {
namespace {

// Grey level for a cell value (image convention: white free).
std::uint8_t shade(std::int8_t v) {
  if (v < 0 || v > 100) return 205;
  return static_cast<std::uint8_t>(std::lround(255.0 - 2.55 * v));
}

// Mean of the colour channels of an image pixel, scaled to 0..255.
std::uint8_t imageGrey(const MapImage& im, int x, int row) {
  const std::uint32_t colours = im.channels >= 3 ? 3 : 1;
  double sum = 0.0;
  for (std::uint32_t c = 0; c < colours; ++c) {
    sum += im.sample(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(row), c);
  }
  return static_cast<std::uint8_t>(std::lround(255.0 * sum / (colours * im.maxval)));
}

}  // namespace

core::Result<std::vector<std::uint8_t>> renderPreview(const core::OccupancyGrid& grid,
                                                      const std::vector<core::Segment>& walls,
                                                      const PreviewParams& params) {
  if (grid.width == 0 || grid.height == 0 ||
      grid.data.size() != std::size_t{grid.width} * grid.height || !(grid.resolution > 0.0)) {
    return core::makeError("preview: inconsistent occupancy grid");
  }
  const int w = static_cast<int>(grid.width);
  const int h = static_cast<int>(grid.height);
  cv::Mat grey(h, w, CV_8UC1);
  const MapImage* im = params.image;
  if (im && (im->width != grid.width || im->height != grid.height ||
             im->samples.size() != std::size_t{im->width} * im->height * im->channels)) {
    return core::makeError("preview: the image does not match the grid");
  }
  for (int y = 0; y < h; ++y) {
    const std::int8_t* src = grid.data.data() + static_cast<std::size_t>(y) * grid.width;
    std::uint8_t* dst = grey.ptr<std::uint8_t>(h - 1 - y);  // image row 0 is the top
    for (int x = 0; x < w; ++x) dst[x] = im ? imageGrey(*im, x, h - 1 - y) : shade(src[x]);
  }
  const double scale =
      std::clamp(static_cast<double>(std::max(params.max_side, 16)) / std::max(w, h), 0.01, 3.0);
  cv::Mat base;
  cv::resize(grey, base, cv::Size(), scale, scale,
             scale < 1.0 ? cv::INTER_AREA : cv::INTER_NEAREST);
  cv::Mat img;
  cv::cvtColor(base, img, cv::COLOR_GRAY2BGR);
  // Planning frame -> cell coordinates -> image pixels.
  const core::Pose2 inv = params.transform.compose(grid.origin).inverse();
  constexpr int kShift = 4;
  auto pixel = [&](const core::Vec2& p) {
    const core::Vec2 c = inv.apply(p) / grid.resolution;  // cell units, corner (0,0) at 0
    const double px = c.x() * scale;
    const double py = (h - c.y()) * scale;
    return cv::Point(static_cast<int>(std::lround(px * (1 << kShift))),
                     static_cast<int>(std::lround(py * (1 << kShift))));
  };
  const int thickness = scale >= 1.5 ? 2 : 1;
  for (const core::Segment& s : walls) {
    if (!core::isFinite(s.a) || !core::isFinite(s.b)) continue;
    cv::line(img, pixel(s.a), pixel(s.b), cv::Scalar(0, 0, 230), thickness, cv::LINE_8, kShift);
  }
  std::vector<std::uint8_t> png;
  try {
    if (!cv::imencode(".png", img, png, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
      return core::makeError("preview: PNG encoding failed");
    }
  } catch (const cv::Exception& e) {
    return core::makeError(std::string("preview: PNG encoding failed: ") + e.what());
  }
  return png;
}

}  // namespace pecman::mapping::tools
