#include "central/mapping/map_image.hpp"

#include <climits>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <utility>

namespace pecman::mapping {
namespace {

constexpr std::uint8_t kPngMagic[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

bool isPng(std::span<const std::uint8_t> b) {
  if (b.size() < 8) return false;
  for (std::size_t i = 0; i < 8; ++i) {
    if (b[i] != kPngMagic[i]) return false;
  }
  return true;
}

// The width and height of a PNG from its IHDR chunk, within the limits.
core::Result<std::pair<std::uint32_t, std::uint32_t>> pngSize(std::span<const std::uint8_t> bytes,
                                                              const std::string& src,
                                                              const ImageLimits& limits) {
  if (!isPng(bytes)) return core::makeError(src + ": not a PNG image (bad signature)");
  // The first chunk must be IHDR: length(4) "IHDR" width(4) height(4) ...
  if (bytes.size() < 33 || be32(bytes.data() + 8) != 13 || bytes[12] != 'I' || bytes[13] != 'H' ||
      bytes[14] != 'D' || bytes[15] != 'R') {
    return core::makeError(src + ": PNG truncated or corrupt: expected the IHDR chunk first");
  }
  const std::uint32_t w = be32(bytes.data() + 16);
  const std::uint32_t h = be32(bytes.data() + 20);
  if (w == 0 || h == 0) return core::makeError(src + ": PNG header: width and height must be > 0");
  if (w > limits.max_side || h > limits.max_side || std::uint64_t{w} * h > limits.max_pixels) {
    std::ostringstream os;
    os << src << ": PNG header: image of " << w << " x " << h
       << " pixels exceeds the limit (sides <= " << limits.max_side
       << ", pixels <= " << limits.max_pixels << ")";
    return core::makeError(os.str());
  }
  return std::pair{w, h};
}

bool isPnm(std::span<const std::uint8_t> b) {
  return b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7';
}

// The content of a file that is not an image is not shown (it may be any
// readable file: the YAML's `image` names it).
core::Error unrecognised(std::string_view source, std::span<const std::uint8_t> bytes) {
  return core::makeError(std::string(source) +
                         ": unrecognised image format (expected PGM/PPM with magic P2, P3, P5, "
                         "P6, or PNG), " +
                         (bytes.empty() ? "got an empty file" : "the file starts with neither"));
}

// Copies an 8- or 16-bit OpenCV image into MapImage samples.
template <class T>
void copySamples(const cv::Mat& m, MapImage& img) {
  img.samples.resize(std::size_t{img.width} * img.height * img.channels);
  std::size_t k = 0;
  for (int r = 0; r < m.rows; ++r) {
    const T* row = m.ptr<T>(r);
    const std::size_t n = std::size_t{img.width} * img.channels;
    for (std::size_t i = 0; i < n; ++i) img.samples[k++] = static_cast<std::uint16_t>(row[i]);
  }
}

}  // namespace

core::Result<MapImage> decodePng(std::span<const std::uint8_t> bytes, std::string_view source,
                                 const ImageLimits& limits) {
  const std::string src(source);
  auto size = pngSize(bytes, src, limits);
  if (!size) return size.error();
  const auto [w, h] = *size;
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
    return core::makeError(src + ": PNG file larger than 2 GiB");
  }
  cv::Mat m;
  try {
    // imdecode only reads the buffer; OpenCV's API wants a non-const Mat.
    const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8UC1,
                      const_cast<std::uint8_t*>(bytes.data()));
    m = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
  } catch (const std::exception& e) {
    return core::makeError(src + ": PNG could not be decoded: " + e.what());
  }
  if (m.empty()) return core::makeError(src + ": PNG could not be decoded (corrupt or truncated)");
  if (m.cols != static_cast<int>(w) || m.rows != static_cast<int>(h) || m.channels() < 1 ||
      m.channels() > 4 || (m.depth() != CV_8U && m.depth() != CV_16U)) {
    return core::makeError(src + ": PNG decoded to an unexpected pixel layout");
  }
  MapImage img;
  img.width = w;
  img.height = h;
  img.channels = static_cast<std::uint32_t>(m.channels());
  img.maxval = m.depth() == CV_8U ? 255u : 65535u;
  if (m.depth() == CV_8U) {
    copySamples<std::uint8_t>(m, img);
  } else {
    copySamples<std::uint16_t>(m, img);
  }
  return img;
}

core::Result<MapImage> decodeMapImage(std::span<const std::uint8_t> bytes, std::string_view source,
                                      const ImageLimits& limits) {
  if (isPng(bytes)) return decodePng(bytes, source, limits);
  if (isPnm(bytes)) return decodePnm(bytes, source, limits);
  return unrecognised(source, bytes);
}

core::Result<void> checkMapImageHeader(std::span<const std::uint8_t> head, std::string_view source,
                                       const ImageLimits& limits) {
  if (isPng(head)) {
    auto size = pngSize(head, std::string(source), limits);
    if (!size) return size.error();
    return {};
  }
  if (isPnm(head)) return checkPnmHeader(head, source, limits);
  return unrecognised(source, head);
}

}  // namespace pecman::mapping
