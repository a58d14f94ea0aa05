// Point clouds from other tools: PLY with double or float coordinates and PCD, through PCL.
#include "tactex/estimation/belief/point_cloud_io.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace tactex::estimation {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(PointCloudIoTest, ReadsDoublePlyWithExtraProperties) {
  const std::string path =
      writeFile("tactex_cloud_double.ply",
                "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                "property double z\nproperty double std\nend_header\n0.0123456789 -0.02 0.03 0.5\n"
                "1 2 3 0.1\n");
  const Eigen::Matrix3Xd points = readPointCloud(path);
  ASSERT_EQ(points.cols(), 2);
  EXPECT_DOUBLE_EQ(points(0, 0), 0.0123456789);  // doubles stay doubles
  EXPECT_DOUBLE_EQ(points(1, 0), -0.02);
  EXPECT_DOUBLE_EQ(points(2, 1), 3.0);
  std::remove(path.c_str());
}

TEST(PointCloudIoTest, ReadsFloatPcd) {
  const std::string path =
      writeFile("tactex_cloud.pcd",
                "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
                "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n0.5 0 0\n0 0.25 0\n0 0 -1\n");
  const Eigen::Matrix3Xd points = readPointCloud(path);
  ASSERT_EQ(points.cols(), 3);
  EXPECT_FLOAT_EQ(static_cast<float>(points(0, 0)), 0.5F);
  EXPECT_FLOAT_EQ(static_cast<float>(points(1, 1)), 0.25F);
  EXPECT_FLOAT_EQ(static_cast<float>(points(2, 2)), -1.0F);
  std::remove(path.c_str());
}

TEST(PointCloudIoTest, ErrorsNameTheFile) {
  EXPECT_THROW((void)readPointCloud("/nonexistent/cloud.ply"), std::invalid_argument);
  const std::string no_z =
      writeFile("tactex_cloud_no_z.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                "end_header\n1 2\n");
  try {
    (void)readPointCloud(no_z);
    FAIL() << "a cloud without z was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(no_z), std::string::npos) << e.what();
  }
  const std::string text = writeFile("tactex_cloud.txt", "1 2 3\n");
  EXPECT_THROW((void)readPointCloud(text), std::invalid_argument);
  std::remove(no_z.c_str());
  std::remove(text.c_str());
}

}  // namespace
}  // namespace tactex::estimation
