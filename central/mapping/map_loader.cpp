#include "central/mapping/map_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"

namespace pecman::mapping {
namespace {

// The map_server rules of map_loader.hpp for one pixel.
class PixelRule {
 public:
  PixelRule(const MapYaml& y, std::uint32_t maxval) : y_(y), max_(static_cast<double>(maxval)) {}

  // `colour_mean`: mean of the colour channels; `alpha`: the alpha sample
  // (maxval if the image has none); `with_alpha`: whether it has one.
  std::int8_t value(double colour_mean, double alpha, bool with_alpha) const {
    switch (y_.mode) {
      case MapMode::kRaw: {
        const double v = std::round(colour_mean * 255.0 / max_);
        return (v >= 0.0 && v <= 100.0) ? static_cast<std::int8_t>(v) : std::int8_t{-1};
      }
      case MapMode::kScale: {
        if (with_alpha && alpha != max_) return -1;
        const double occ = occupancy(colour_mean);
        if (occ > y_.occupied_thresh) return 100;
        if (occ < y_.free_thresh) return 0;
        const double r = (occ - y_.free_thresh) / (y_.occupied_thresh - y_.free_thresh);
        return static_cast<std::int8_t>(std::clamp(std::nearbyint(r * 100.0), 0.0, 100.0));
      }
      case MapMode::kTrinary:
        break;
    }
    // Trinary: alpha counts as a fourth channel (colour_mean is over 3).
    const double mean = with_alpha ? (3.0 * colour_mean + alpha) / 4.0 : colour_mean;
    const double occ = occupancy(mean);
    if (occ > y_.occupied_thresh) return 100;
    if (occ < y_.free_thresh) return 0;
    return -1;
  }

 private:
  double occupancy(double mean) const { return y_.negate ? mean / max_ : (max_ - mean) / max_; }

  const MapYaml& y_;
  double max_;
};

void fillGrey(const MapImage& img, const PixelRule& rule, core::OccupancyGrid& g) {
  // One value per grey level: a lookup table (<= 65536 entries) when the
  // image has more pixels than grey levels; for a small image with a large
  // maxval (16-bit) the table would cost more than the pixels, so each pixel
  // goes through the same rule directly (the same values either way).
  const auto level = [&](std::size_t v) {
    return rule.value(static_cast<double>(v), static_cast<double>(img.maxval), false);
  };
  std::vector<std::int8_t> lut;
  if (std::size_t{img.width} * img.height > img.maxval) {
    lut.resize(std::size_t{img.maxval} + 1);
    for (std::size_t v = 0; v < lut.size(); ++v) lut[v] = level(v);
  }
  for (std::uint32_t row = 0; row < img.height; ++row) {
    const std::uint16_t* src = img.samples.data() + std::size_t{row} * img.width;
    std::int8_t* dst = g.data.data() + std::size_t{img.height - 1 - row} * img.width;
    for (std::uint32_t x = 0; x < img.width; ++x) {
      dst[x] = lut.empty() ? level(src[x]) : lut[src[x]];
    }
  }
}

void fillGeneral(const MapImage& img, const PixelRule& rule, core::OccupancyGrid& g) {
  const std::uint32_t colours = img.channels >= 3 ? 3 : 1;
  const bool alpha = img.hasAlpha();
  for (std::uint32_t row = 0; row < img.height; ++row) {
    std::int8_t* dst = g.data.data() + std::size_t{img.height - 1 - row} * img.width;
    for (std::uint32_t x = 0; x < img.width; ++x) {
      double sum = 0.0;
      for (std::uint32_t c = 0; c < colours; ++c) sum += img.sample(x, row, c);
      const double a = alpha ? img.sample(x, row, img.channels - 1) : img.maxval;
      dst[x] = rule.value(sum / colours, a, alpha);
    }
  }
}

}  // namespace

core::Result<core::OccupancyGrid> imageToGrid(const MapImage& image, const MapYaml& yaml,
                                              std::string_view source) {
  const std::string src(source);
  if (image.width == 0 || image.height == 0 || image.channels < 1 || image.channels > 4 ||
      image.maxval == 0 ||
      image.samples.size() != std::size_t{image.width} * image.height * image.channels) {
    return core::makeError(src + ": inconsistent image (size, channels or sample count)");
  }
  core::OccupancyGrid g;
  g.width = image.width;
  g.height = image.height;
  g.resolution = yaml.resolution;
  g.origin = yaml.origin;
  g.data.resize(std::size_t{image.width} * image.height);
  const PixelRule rule(yaml, image.maxval);
  if (image.channels == 1) {
    fillGrey(image, rule, g);
  } else {
    fillGeneral(image, rule, g);
  }
  return g;
}

core::Result<core::OccupancyGrid> gridFromImageBytes(std::span<const std::uint8_t> bytes,
                                                     const MapYaml& yaml, std::string_view source,
                                                     const ImageLimits& limits) {
  auto img = decodeMapImage(bytes, source, limits);
  if (!img) return img.error();
  return imageToGrid(*img, yaml, source);
}

core::Result<std::vector<std::uint8_t>> readFileBytes(const std::string& path,
                                                      std::uint64_t max_bytes) {
  auto text = infra::readRegularFile(path, static_cast<std::size_t>(max_bytes));
  if (!text) return text.error();
  return std::vector<std::uint8_t>(text->begin(), text->end());
}

namespace {

// The image file's bytes; its header is checked on the first kImageHeadBytes
// before a larger file is read whole (a 400 MB file with a bad header is
// refused after reading 64 KiB). File errors are given as the YAML's `image`
// key's; header errors as decodeMapImage gives them (naming the image).
constexpr std::size_t kImageHeadBytes = 64 * 1024;

core::Result<std::vector<std::uint8_t>> readImageFile(const LoadedMap& m,
                                                      const ImageLimits& limits) {
  const auto keyed = [&](const core::Error& e) {
    return infra::printableError(core::makeError(
        m.yaml_path + ":" + std::to_string(m.yaml.image_line) + ": key 'image': " + e.message));
  };
  auto head = infra::readRegularFilePrefix(m.image_path, kImageHeadBytes);
  if (!head) return keyed(head.error());
  if (head->bytes.size() == head->file_size) {
    return std::vector<std::uint8_t>(head->bytes.begin(), head->bytes.end());
  }
  const auto* p = reinterpret_cast<const std::uint8_t*>(head->bytes.data());
  if (auto ok = checkMapImageHeader({p, head->bytes.size()}, m.image_path, limits); !ok) {
    return infra::printableError(ok.error());
  }
  auto bytes = readFileBytes(m.image_path, kMaxImageFileBytes);
  if (!bytes) return keyed(bytes.error());
  return bytes;
}

}  // namespace

core::Result<LoadedMap> loadMap(const std::string& yaml_path, const ImageLimits& limits) {
  auto text = infra::readRegularFile(yaml_path, kMaxMapYamlBytes);
  if (!text) return text.error();
  auto yaml = parseMapYaml(*text, yaml_path);
  if (!yaml) return yaml.error();
  LoadedMap out;
  out.yaml = std::move(*yaml);
  out.yaml_path = yaml_path;
  const std::filesystem::path image(out.yaml.image);
  out.image_path = image.is_absolute()
                       ? image.string()
                       : (std::filesystem::path(yaml_path).parent_path() / image).string();
  auto bytes = readImageFile(out, limits);
  if (!bytes) return bytes.error();
  auto grid = gridFromImageBytes(*bytes, out.yaml, out.image_path, limits);
  if (!grid) return infra::printableError(grid.error());
  out.grid = std::move(*grid);
  return out;
}

}  // namespace pecman::mapping
