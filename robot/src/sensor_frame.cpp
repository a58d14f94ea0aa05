// Checks a reading before any estimator uses it: a NaN or an impossible depth must be refused
// at the boundary, with the joint or pixel named, rather than poison a point cloud.
#include "tactex/robot/sensor_frame.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tactex::robot {
namespace {

constexpr const char* kJointNames[kJointCount] = {
    "wrist", "left_finger", "right_finger", "left_pitch", "right_pitch", "left_roll", "right_roll"};
constexpr const char* kSideNames[2] = {"left", "right"};

[[noreturn]] void reject(double time, const std::string& what) {
  std::ostringstream message;
  message << "SensorFrame at t = " << time << " s: " << what;
  throw std::invalid_argument(message.str());
}

void validateMap(const SensorFrame& frame, int side, const GripperModel& model) {
  const TactileMap& map = frame.tactile[side];
  const TactileSensorGeometry& sensor = model.sensor;
  if (map.depth.rows() != sensor.rows || map.depth.cols() != sensor.cols ||
      map.valid.rows() != sensor.rows || map.valid.cols() != sensor.cols) {
    std::ostringstream what;
    what << kSideNames[side] << " tactile map is " << map.depth.rows() << " x " << map.depth.cols()
         << " (mask " << map.valid.rows() << " x " << map.valid.cols() << "), expected "
         << sensor.rows << " x " << sensor.cols;
    reject(frame.time, what.str());
  }
  const auto limit = static_cast<float>(sensor.gel_thickness * (1.0 + 1e-6));
  for (int row = 0; row < sensor.rows; ++row) {
    for (int col = 0; col < sensor.cols; ++col) {
      const float depth = map.depth(row, col);
      if (std::isfinite(depth) && depth >= 0.0F && depth <= limit) continue;
      std::ostringstream what;
      what << kSideNames[side] << " tactile pixel (row " << row << ", col " << col
           << ") depth = " << depth << " m, expected a finite value in [0, " << sensor.gel_thickness
           << "]";
      reject(frame.time, what.str());
    }
  }
}

}  // namespace

void TactileMap::resize(int rows, int cols) {
  depth.setZero(rows, cols);
  valid.setZero(rows, cols);
}

int TactileMap::contactPixelCount() const {
  return valid.cast<int>().sum();
}

void validateSensorFrame(const SensorFrame& frame, const GripperModel& model) {
  if (!std::isfinite(frame.time)) reject(frame.time, "time stamp is not finite");
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (std::isfinite(frame.joints[joint])) continue;
    std::ostringstream what;
    what << "joint " << kJointNames[joint] << " = " << frame.joints[joint]
         << ", expected a finite value";
    reject(frame.time, what.str());
  }
  if (!frame.flange_pose.matrix().allFinite()) reject(frame.time, "flange pose is not finite");
  for (int side = 0; side < 2; ++side)
    validateMap(frame, side, model);
}

}  // namespace tactex::robot
