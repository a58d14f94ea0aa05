// Frame recordings: exact round trip, and damaged files refused with the file named.
#include "tactex/robot/frame_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace tactex::robot {
namespace {

SensorFrame randomFrame(const GripperModel& model, std::mt19937_64& rng, double time) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SensorFrame frame;
  frame.time = time;
  for (int j = 0; j < kJointCount; ++j)
    frame.joints[j] = unit(rng) - 0.5;
  frame.flange_pose = Eigen::Translation3d(unit(rng), unit(rng), unit(rng)) *
                      Eigen::AngleAxisd(unit(rng) * 3, Eigen::Vector3d(1, 2, 3).normalized());
  for (TactileMap& map : frame.tactile) {
    map.resize(model.sensor.rows, model.sensor.cols);
    for (int r = 0; r < model.sensor.rows; ++r) {
      for (int c = 0; c < model.sensor.cols; ++c) {
        if (unit(rng) < 0.3) {
          map.valid(r, c) = 1;
          map.depth(r, c) = static_cast<float>(unit(rng) * model.sensor.gel_thickness);
        }
      }
    }
  }
  return frame;
}

class FrameLogTest : public ::testing::Test {
 protected:
  // One file per test and process: ctest runs the tests of this fixture side by side.
  std::string path_ = ::testing::TempDir() + "/tactex_frame_log_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                      std::to_string(::getpid()) + ".bin";
  void TearDown() override { std::remove(path_.c_str()); }
};

TEST_F(FrameLogTest, RoundTripsEveryFieldExactly) {
  GripperModel model;
  model.roller_radius = 0.021;
  std::mt19937_64 rng(7);
  std::vector<SensorFrame> written;
  {
    FrameLogWriter writer(path_, model);
    for (int i = 0; i < 5; ++i) {
      written.push_back(randomFrame(model, rng, 0.01 * i));
      writer.append(written.back());
    }
    EXPECT_EQ(writer.framesWritten(), 5);
  }
  const FrameLog log = readFrameLog(path_);
  EXPECT_DOUBLE_EQ(log.model.roller_radius, 0.021);
  ASSERT_EQ(log.frames.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(log.frames[i].time, written[i].time);
    EXPECT_EQ(log.frames[i].joints, written[i].joints);
    EXPECT_TRUE(log.frames[i].flange_pose.matrix() == written[i].flange_pose.matrix());
    for (int side = 0; side < 2; ++side) {
      EXPECT_EQ(log.frames[i].tactile[side].depth, written[i].tactile[side].depth);
      EXPECT_EQ(log.frames[i].tactile[side].valid, written[i].tactile[side].valid);
    }
  }
}

TEST_F(FrameLogTest, RefusesToWriteANanFrame) {
  const GripperModel model;
  std::mt19937_64 rng(1);
  FrameLogWriter writer(path_, model);
  SensorFrame frame = randomFrame(model, rng, 0.0);
  frame.joints[kLeftRoll] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(writer.append(frame), std::invalid_argument);
  EXPECT_EQ(writer.framesWritten(), 0);
}

TEST_F(FrameLogTest, ATruncatedFileIsRefusedWithItsName) {
  const GripperModel model;
  std::mt19937_64 rng(2);
  {
    FrameLogWriter writer(path_, model);
    writer.append(randomFrame(model, rng, 0.0));
    writer.append(randomFrame(model, rng, 0.01));
  }
  std::filesystem::resize_file(path_, std::filesystem::file_size(path_) - 10);
  try {
    (void)readFrameLog(path_);
    FAIL() << "a truncated log was read";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path_), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  }
}

TEST_F(FrameLogTest, AFileOfAnotherKindIsRefused) {
  std::ofstream(path_) << "ply\nformat ascii 1.0\n";
  EXPECT_THROW((void)readFrameLog(path_), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::robot
