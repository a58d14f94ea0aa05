// The PNG pictures the tools write: drawing lands on the right pixels and libpng reads the file
// back unchanged.
#include "png_canvas.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <string>
#include <vector>

namespace tactex::cli {
namespace {

std::vector<std::uint8_t> readRgb(const std::string& path, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_NE(png_image_begin_read_from_file(&image, path.c_str()), 0) << path;
  image.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(image));
  EXPECT_NE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr), 0);
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
  return pixels;
}

TEST(PngCanvasTest, TriangleCoversItsInteriorOnly) {
  PngCanvas canvas(40, 30);
  canvas.fillTriangle({5, 5}, {35, 5}, {5, 25}, {255, 0, 0});
  EXPECT_EQ(canvas.pixel(8, 8), (Rgb{255, 0, 0}));
  EXPECT_EQ(canvas.pixel(33, 23), (Rgb{255, 255, 255}));  // beyond the hypotenuse
  EXPECT_EQ(canvas.pixel(2, 2), (Rgb{255, 255, 255}));
}

TEST(PngCanvasTest, FileRoundTripsThroughLibpng) {
  PngCanvas canvas(16, 8, {10, 20, 30});
  canvas.drawLine({0, 4}, {15, 4}, {200, 100, 50});
  const std::string path = ::testing::TempDir() + "/tactex_canvas_test.png";
  canvas.writePng(path);
  int width = 0;
  int height = 0;
  const std::vector<std::uint8_t> rgb = readRgb(path, width, height);
  ASSERT_EQ(width, 16);
  ASSERT_EQ(height, 8);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Rgb expected = canvas.pixel(x, y);
      const std::size_t offset = (static_cast<std::size_t>(y) * 16 + x) * 3;
      ASSERT_EQ(rgb[offset], expected[0]);
      ASSERT_EQ(rgb[offset + 1], expected[1]);
      ASSERT_EQ(rgb[offset + 2], expected[2]);
    }
  }
  EXPECT_EQ(canvas.pixel(7, 4), (Rgb{200, 100, 50}));
  std::remove(path.c_str());
}

TEST(PngCanvasTest, UnwritablePathIsNamed) {
  const PngCanvas canvas(4, 4);
  try {
    canvas.writePng("/nonexistent/dir/picture.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/picture.png"), std::string::npos);
  }
}

TEST(PngCanvasTest, HeatColourRunsFromDarkToBright) {
  const Rgb low = heatColour(0.0);
  const Rgb high = heatColour(1.0);
  EXPECT_LT(low[0] + low[1] + low[2], high[0] + high[1] + high[2]);
  EXPECT_EQ(heatColour(-3.0), low);
  EXPECT_EQ(heatColour(7.0), high);
}

}  // namespace
}  // namespace tactex::cli
