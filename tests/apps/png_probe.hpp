// Reads a PNG back with libpng and measures what a reader would see: its size, how many
// distinct colours a region holds and how much of it is not page background.
#pragma once

#include <png.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace tactex::figures::testing {

using Rgb = std::array<std::uint8_t, 3>;

struct PngImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes per pixel

  [[nodiscard]] Rgb pixel(int x, int y) const {
    const std::size_t offset = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[offset], rgb[offset + 1], rgb[offset + 2]};
  }
};

// Throws std::runtime_error when libpng cannot read `path`.
inline PngImage readPng(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    throw std::runtime_error(path + ": not a readable PNG: " + image.message);
  }
  image.format = PNG_FORMAT_RGB;
  PngImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr) == 0) {
    throw std::runtime_error(path + ": PNG data unreadable: " + image.message);
  }
  return out;
}

// A rectangle as fractions of the image: [x0, x1) x [y0, y1), y downward.
struct Region {
  double x0 = 0.0;
  double x1 = 1.0;
  double y0 = 0.0;
  double y1 = 1.0;
};

template <typename Visit>
void forEachPixel(const PngImage& image, const Region& region, Visit visit) {
  const int x0 = static_cast<int>(region.x0 * image.width);
  const int x1 = static_cast<int>(region.x1 * image.width);
  const int y0 = static_cast<int>(region.y0 * image.height);
  const int y1 = static_cast<int>(region.y1 * image.height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x)
      visit(x, y, image.pixel(x, y));
  }
}

inline int distinctColours(const PngImage& image, const Region& region = {}) {
  std::set<Rgb> colours;
  forEachPixel(image, region, [&](int, int, const Rgb& c) { colours.insert(c); });
  return static_cast<int>(colours.size());
}

inline double nonWhiteFraction(const PngImage& image, const Region& region = {}) {
  long non_white = 0;
  long total = 0;
  forEachPixel(image, region, [&](int, int, const Rgb& c) {
    ++total;
    if (c != Rgb{255, 255, 255}) ++non_white;
  });
  return total > 0 ? static_cast<double>(non_white) / static_cast<double>(total) : 0.0;
}

// Pixels within `tolerance` per channel of `colour`.
inline long countNear(const PngImage& image, const Rgb& colour, int tolerance,
                      const Region& region = {}) {
  long count = 0;
  forEachPixel(image, region, [&](int, int, const Rgb& c) {
    bool near = true;
    for (int k = 0; k < 3; ++k)
      near = near && std::abs(int{c[k]} - int{colour[k]}) <= tolerance;
    if (near) ++count;
  });
  return count;
}

}  // namespace tactex::figures::testing
