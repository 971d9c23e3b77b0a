// Netpbm decoding (P2, P3, P5, P6): a small hand-written parser, so that the
// limits are checked before allocation and every error says where it is.
#include <sstream>

#include "central/mapping/map_image.hpp"

namespace pecman::mapping {
namespace {

bool isSpace(std::uint8_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

class PnmReader {
 public:
  PnmReader(std::span<const std::uint8_t> bytes, std::string_view source)
      : b_(bytes), source_(source) {}

  core::Error fail(const std::string& what) const {
    std::ostringstream os;
    os << source_ << ":" << line_ << ": " << what;
    return core::Error{os.str()};
  }

  // Skips whitespace and '#' comments (to the end of the line).
  void skipSpace() {
    while (pos_ < b_.size()) {
      const std::uint8_t c = b_[pos_];
      if (c == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n' && b_[pos_] != '\r') ++pos_;
      } else if (isSpace(c)) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        return;
      }
    }
  }

  // Reads an unsigned decimal token (at most 10 digits, < 2^32). On failure
  // returns false and `got` describes what was there.
  bool unsignedToken(std::uint32_t& out, std::string& got) {
    skipSpace();
    std::uint64_t v = 0;
    std::size_t digits = 0;
    const std::size_t start = pos_;
    while (pos_ < b_.size() && b_[pos_] >= '0' && b_[pos_] <= '9') {
      v = v * 10 + static_cast<std::uint64_t>(b_[pos_] - '0');
      ++pos_;
      if (++digits > 10 || v > 0xFFFFFFFFull) break;
    }
    const bool ended = pos_ >= b_.size() || isSpace(b_[pos_]) || b_[pos_] == '#';
    got = describe(start);
    if (digits == 0 || digits > 10 || v > 0xFFFFFFFFull || !ended) return false;
    out = static_cast<std::uint32_t>(v);
    return true;
  }

  std::string describe(std::size_t start) const {
    if (start >= b_.size()) return "the end of the file";
    std::string s;
    for (std::size_t i = start; i < b_.size() && s.size() < 12 && !isSpace(b_[i]); ++i) {
      const std::uint8_t c = b_[i];
      s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    }
    return "'" + s + "'";
  }

  core::Result<MapImage> run(const ImageLimits& limits) {
    auto head = header(limits);
    if (!head) return head.error();
    const char kind = static_cast<char>(b_[1]);
    const bool plain = kind == '2' || kind == '3';
    const std::size_t count = std::size_t{head->width} * head->height * head->channels;
    if (plain) return readPlain(std::move(*head), count);
    return readRaw(std::move(*head), count);
  }

  // Magic, width, height, maxval and the limits; no samples.
  core::Result<MapImage> header(const ImageLimits& limits) {
    const char kind = static_cast<char>(b_[1]);
    MapImage img;
    img.channels = (kind == '3' || kind == '6') ? 3u : 1u;
    pos_ = 2;
    std::string got;
    if (!unsignedToken(img.width, got) || img.width == 0) {
      return fail("header: expected the image width (a positive integer), got " + got);
    }
    if (!unsignedToken(img.height, got) || img.height == 0) {
      return fail("header: expected the image height (a positive integer), got " + got);
    }
    if (!unsignedToken(img.maxval, got) || img.maxval == 0 || img.maxval > 65535) {
      return fail("header: expected maxval (an integer in 1..65535), got " + got);
    }
    if (auto bad = checkLimits(img, limits)) return *bad;
    return img;
  }

  std::optional<core::Error> checkLimits(const MapImage& img, const ImageLimits& limits) const {
    const std::uint64_t pixels = std::uint64_t{img.width} * img.height;
    if (img.width > limits.max_side || img.height > limits.max_side || pixels > limits.max_pixels) {
      std::ostringstream os;
      os << "header: image of " << img.width << " x " << img.height
         << " pixels exceeds the limit (sides <= " << limits.max_side
         << ", pixels <= " << limits.max_pixels << ")";
      return fail(os.str());
    }
    return std::nullopt;
  }

  core::Result<MapImage> readRaw(MapImage img, std::size_t count) {
    // Exactly one whitespace byte separates maxval from the pixel data.
    if (pos_ >= b_.size() || !isSpace(b_[pos_])) {
      return fail("header: expected one whitespace byte after maxval, got the end of the file");
    }
    ++pos_;
    const std::size_t bytes_per = img.maxval > 255 ? 2 : 1;
    const std::size_t need = count * bytes_per;
    const std::size_t have = b_.size() - pos_;
    if (have < need) {
      return fail("pixel data truncated: expected " + std::to_string(need) + " bytes for " +
                  std::to_string(img.width) + " x " + std::to_string(img.height) + " pixels, got " +
                  std::to_string(have));
    }
    img.samples.resize(count);
    const std::uint8_t* p = b_.data() + pos_;
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint16_t v =
          bytes_per == 1 ? p[i] : static_cast<std::uint16_t>((p[2 * i] << 8) | p[2 * i + 1]);
      if (v > img.maxval) return sampleTooBig(img, i, v);
      img.samples[i] = v;
    }
    return img;
  }

  core::Result<MapImage> readPlain(MapImage img, std::size_t count) {
    // Each plain sample needs at least two bytes (digit + separator), which
    // bounds the allocation by the input size.
    if (count > b_.size() / 2 + 1) {
      return fail("pixel data truncated: expected " + std::to_string(count) +
                  " sample values, the file is too short to hold them");
    }
    img.samples.resize(count);
    std::string got;
    for (std::size_t i = 0; i < count; ++i) {
      std::uint32_t v = 0;
      if (!unsignedToken(v, got)) {
        return fail("expected sample value " + std::to_string(i + 1) + " of " +
                    std::to_string(count) + " (an integer in 0.." + std::to_string(img.maxval) +
                    "), got " + got);
      }
      if (v > img.maxval) return sampleTooBig(img, i, v);
      img.samples[i] = static_cast<std::uint16_t>(v);
    }
    return img;
  }

  core::Error sampleTooBig(const MapImage& img, std::size_t i, std::uint32_t v) const {
    const std::size_t pixel = i / img.channels;
    std::ostringstream os;
    os << "sample value " << v << " at pixel (x " << pixel % img.width << ", row "
       << pixel / img.width << ") exceeds maxval " << img.maxval;
    return fail(os.str());
  }

 private:
  std::span<const std::uint8_t> b_;
  std::string_view source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

namespace {

std::optional<core::Error> checkMagic(std::span<const std::uint8_t> bytes,
                                      std::string_view source) {
  if (bytes.size() < 2 || bytes[0] != 'P') {
    return core::makeError(std::string(source) +
                           ": not a Netpbm image (expected the magic 'P2', 'P3', 'P5' or 'P6')");
  }
  const char kind = static_cast<char>(bytes[1]);
  if (kind == '1' || kind == '4') {
    return core::makeError(std::string(source) +
                           ": PBM bitmaps (P1/P4) are not supported; expected PGM (P2/P5), PPM "
                           "(P3/P6) or PNG");
  }
  if (kind != '2' && kind != '3' && kind != '5' && kind != '6') {
    return core::makeError(std::string(source) +
                           ": unsupported Netpbm variant; expected the magic 'P2', 'P3', 'P5' "
                           "or 'P6'");
  }
  return std::nullopt;
}

}  // namespace

core::Result<MapImage> decodePnm(std::span<const std::uint8_t> bytes, std::string_view source,
                                 const ImageLimits& limits) {
  if (auto bad = checkMagic(bytes, source)) return *bad;
  return PnmReader(bytes, source).run(limits);
}

core::Result<void> checkPnmHeader(std::span<const std::uint8_t> bytes, std::string_view source,
                                  const ImageLimits& limits) {
  if (auto bad = checkMagic(bytes, source)) return *bad;
  auto head = PnmReader(bytes, source).header(limits);
  if (!head) return head.error();
  return {};
}

}  // namespace pecman::mapping
