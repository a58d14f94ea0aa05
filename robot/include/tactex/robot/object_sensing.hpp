// What the robot knows of the object in its hand, from its own sensing: where the object is
// in the hand, and which surface points one exploration has touched. The mission's nodes see
// the object only through this interface; the tactile reconstruction (tactex::nodes) and the
// simulator's idealized sensing (tactex::sim) implement it.
//
// The object frame is the sensing's own and stays fixed for a mission: every point and pose
// it gives is in it. It need not be the object's true frame.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "tactex/robot/sensor_frame.hpp"

namespace tactex::robot {

enum class SectionStatus {
  kSensed,     // points of the section were gathered
  kNoContact,  // the rollers did not touch the object during the revolution
  kFailed,     // the sensing could not make sense of the frames (the reason says why)
};

[[nodiscard]] const char* toString(SectionStatus status);

struct SensedSection {
  SectionStatus status = SectionStatus::kFailed;
  std::string reason;           // one line with the numbers
  Eigen::Matrix3Xd new_points;  // object frame (m): touched during this revolution
  Eigen::Matrix3Xd all_points;  // object frame (m): everything touched so far, this included
  // The section's axis in the object frame (unit): the roller axis the object turned about.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  [[nodiscard]] bool sensed() const { return status == SectionStatus::kSensed; }
};

class ObjectSensing {
 public:
  virtual ~ObjectSensing() = default;

  // Every reading of the grasper, in order, whatever motion produced it. Throws
  // std::invalid_argument for a frame that fails validateSensorFrame; the state is then
  // unchanged.
  virtual void observe(const SensorFrame& frame) = 0;

  // Whether the object is pressed on a surface now: changing the roller pitch then leaves it
  // still instead of dragging it (GripperModel::objectAngularVelocity).
  virtual void setObjectPressed(bool pressed) = 0;

  // Brackets one exploration revolution: frames observed in between belong to the section.
  virtual void beginSection() = 0;
  [[nodiscard]] virtual SensedSection endSection() = 0;

  // Hand <- object as estimated now (after the newest observed frame).
  [[nodiscard]] virtual Eigen::Isometry3d objectInHand() const = 0;

  // Where the belief should measure its radii from (object frame), when the sensing knows a
  // point inside the object; empty when the belief must estimate it from the points.
  [[nodiscard]] virtual std::optional<Eigen::Vector3d> knownCentre() const { return std::nullopt; }

  // A short name for reports ("tactile", "ideal").
  [[nodiscard]] virtual std::string name() const = 0;
};

}  // namespace tactex::robot
