// A small RGB canvas for the pictures the command-line tools write (object silhouettes with
// hole outlines, score heat maps, campaign plots), saved as PNG through libpng.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tactex::cli {

using Rgb = std::array<std::uint8_t, 3>;

class PngCanvas {
 public:
  PngCanvas(int width, int height, Rgb background = {255, 255, 255});

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] Rgb pixel(int x, int y) const;

  void setPixel(int x, int y, Rgb colour);
  void fillRect(int x0, int y0, int x1, int y1, Rgb colour);  // inclusive-exclusive
  // Pixel coordinates: x to the right, y downward.
  void fillTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    Rgb colour);
  void drawLine(const Eigen::Vector2d& from, const Eigen::Vector2d& to, Rgb colour,
                int thickness = 1);
  void drawPolyline(const std::vector<Eigen::Vector2d>& points, Rgb colour, bool closed,
                    int thickness = 1);

  // Throws std::runtime_error naming the path when the file cannot be written.
  void writePng(const std::string& path) const;

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> rgb_;
};

// Perceptually ordered colour for t in [0, 1] (dark blue -> teal -> yellow).
Rgb heatColour(double t);

}  // namespace tactex::cli
