#include "png_canvas.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace tactex::cli {

PngCanvas::PngCanvas(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("PngCanvas: size " + std::to_string(width) + " x " +
                                std::to_string(height) + ", expected at least 1 x 1");
  }
  rgb_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t i = 0; i < rgb_.size(); i += 3) {
    std::copy(background.begin(), background.end(), rgb_.begin() + static_cast<long>(i));
  }
}

Rgb PngCanvas::pixel(int x, int y) const {
  const auto offset = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                       static_cast<std::size_t>(x)) *
                      3;
  return {rgb_[offset], rgb_[offset + 1], rgb_[offset + 2]};
}

void PngCanvas::setPixel(int x, int y, Rgb colour) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const auto offset = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                       static_cast<std::size_t>(x)) *
                      3;
  std::copy(colour.begin(), colour.end(), rgb_.begin() + static_cast<long>(offset));
}

void PngCanvas::fillRect(int x0, int y0, int x1, int y1, Rgb colour) {
  for (int y = std::max(0, y0); y < std::min(height_, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(width_, x1); ++x)
      setPixel(x, y, colour);
  }
}

void PngCanvas::fillTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             const Eigen::Vector2d& c, Rgb colour) {
  const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (std::abs(area) < 1e-12) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
  const int y1 =
      std::min(height_ - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
  auto edge = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
  };
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d centre(x + 0.5, y + 0.5);
      const double w0 = edge(b, c, centre) / area;
      const double w1 = edge(c, a, centre) / area;
      const double w2 = edge(a, b, centre) / area;
      if (w0 >= 0 && w1 >= 0 && w2 >= 0) setPixel(x, y, colour);
    }
  }
}

void PngCanvas::drawLine(const Eigen::Vector2d& from, const Eigen::Vector2d& to, Rgb colour,
                         int thickness) {
  const double length = (to - from).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length * 2)));
  const int half = thickness / 2;
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d p = from + (to - from) * (static_cast<double>(i) / steps);
    const int px = static_cast<int>(std::floor(p.x()));
    const int py = static_cast<int>(std::floor(p.y()));
    fillRect(px - half, py - half, px - half + thickness, py - half + thickness, colour);
  }
}

void PngCanvas::drawPolyline(const std::vector<Eigen::Vector2d>& points, Rgb colour, bool closed,
                             int thickness) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    drawLine(points[i - 1], points[i], colour, thickness);
  }
  if (closed && points.size() > 2) drawLine(points.back(), points.front(), colour, thickness);
}

void PngCanvas::writePng(const std::string& path) const {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"),
                                                       &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot create the PNG file");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": libpng could not start");
  }
  // libpng reports errors by longjmp back to here; no C++ object is created after this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": writing the PNG failed");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width_), static_cast<png_uint_32>(height_), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height_; ++y) {
    const auto offset = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) * 3;
    png_write_row(png, rgb_.data() + offset);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

Rgb heatColour(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  // Piecewise-linear through five anchor colours of a viridis-like ramp.
  static constexpr double kAnchors[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double scaled = t * 4.0;
  const int lo = std::min(3, static_cast<int>(scaled));
  const double w = scaled - lo;
  Rgb colour{};
  for (int k = 0; k < 3; ++k) {
    colour[static_cast<std::size_t>(k)] =
        static_cast<std::uint8_t>(std::lround((1 - w) * kAnchors[lo][k] + w * kAnchors[lo + 1][k]));
  }
  return colour;
}

}  // namespace tactex::cli
