// The boundary check on readings: a bad frame is refused with the joint or pixel named.
#include "tactex/robot/sensor_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tactex::robot {
namespace {

SensorFrame cleanFrame(const GripperModel& model) {
  SensorFrame frame;
  frame.time = 1.5;
  for (auto& map : frame.tactile)
    map.resize(model.sensor.rows, model.sensor.cols);
  frame.tactile[1].depth(3, 4) = 0.001F;
  frame.tactile[1].valid(3, 4) = 1;
  return frame;
}

std::string rejection(const SensorFrame& frame, const GripperModel& model) {
  try {
    validateSensorFrame(frame, model);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SensorFrameTest, AcceptsACleanFrame) {
  const GripperModel model;
  const SensorFrame frame = cleanFrame(model);
  EXPECT_EQ(rejection(frame, model), "");
  EXPECT_EQ(frame.tactile[1].contactPixelCount(), 1);
}

TEST(SensorFrameTest, NamesANanJoint) {
  const GripperModel model;
  SensorFrame frame = cleanFrame(model);
  frame.joints[kRightPitch] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(rejection(frame, model).find("right_pitch"), std::string::npos);
}

TEST(SensorFrameTest, NamesANanPixelWithItsRowAndColumn) {
  const GripperModel model;
  SensorFrame frame = cleanFrame(model);
  frame.tactile[0].depth(7, 9) = std::numeric_limits<float>::quiet_NaN();
  const std::string message = rejection(frame, model);
  EXPECT_NE(message.find("left tactile pixel (row 7, col 9)"), std::string::npos) << message;
}

TEST(SensorFrameTest, RefusesDepthBeyondTheGel) {
  const GripperModel model;
  SensorFrame frame = cleanFrame(model);
  frame.tactile[1].depth(0, 0) = static_cast<float>(2 * model.sensor.gel_thickness);
  EXPECT_NE(rejection(frame, model).find("right tactile pixel (row 0, col 0)"), std::string::npos);
}

TEST(SensorFrameTest, RefusesAMapOfTheWrongSize) {
  const GripperModel model;
  SensorFrame frame = cleanFrame(model);
  frame.tactile[0].resize(10, 10);
  EXPECT_NE(rejection(frame, model).find("expected 32 x 64"), std::string::npos);
}

}  // namespace
}  // namespace tactex::robot
