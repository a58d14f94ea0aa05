// One reading of the Tactile-Enabled Roller Grasper: what a real gripper gives, nothing more.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"

namespace tactex::robot {

// A roller's height map: indentation depth of the object into the gel per pixel (m, >= 0,
// saturated at the gel thickness), rows x cols as in TactileSensorGeometry, and a mask that is
// 1 where the pixel touches the object. Depth is 0 where the mask is 0.
struct TactileMap {
  using DepthImage = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using MaskImage = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  DepthImage depth;
  MaskImage valid;

  void resize(int rows, int cols);  // zero depth, empty mask
  [[nodiscard]] int contactPixelCount() const;
};

struct SensorFrame {
  double time = 0.0;                                              // s since the start
  JointVector joints = JointVector::Zero();                       // X, see JointIndex
  Eigen::Isometry3d flange_pose = Eigen::Isometry3d::Identity();  // world <- flange, from the arm
  std::array<TactileMap, 2> tactile;                              // indexed by index(Side)
};

// Throws std::invalid_argument naming the field (joint, roller, pixel) that is non-finite,
// negative, out of the sensor's size or beyond the gel thickness. Estimators call this before
// they touch a frame, so a bad frame never reaches their state.
void validateSensorFrame(const SensorFrame& frame, const GripperModel& model);

}  // namespace tactex::robot
