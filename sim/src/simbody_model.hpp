// The Simbody multibody behind SimbodyWorld (private to the simulator): building the system,
// applying commands to its prescribed motions and springs, integrating, and reading the true
// joint values and body poses. Simbody types stay behind the pimpl so only two translation
// units compile Simbody headers.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/joints.hpp"
#include "tactex/sim/simbody_world.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::sim {

// Everything the model needs, already checked and placed by SimbodyWorld.
struct SimbodyModelSpec {
  WorldConfig config;
  SimbodyWorldOptions options;
  geometry::TriangleMesh object_mesh;  // object frame, origin at the volume centroid
  Eigen::Isometry3d world_from_flange = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d hand_from_object = Eigen::Isometry3d::Identity();
  std::array<double, 2> finger_position{0.0, 0.0};  // m, first contact, by index(Side)
  std::array<double, 2> finger_setpoint{0.0, 0.0};  // m
  geometry::TriangleMesh plate_mesh;                // world frame
};

class SimbodyModel {
 public:
  explicit SimbodyModel(const SimbodyModelSpec& spec);
  ~SimbodyModel();
  SimbodyModel(const SimbodyModel&) = delete;
  SimbodyModel& operator=(const SimbodyModel&) = delete;

  // Commands take effect at the start of the next advanceTo(); all of them together cost one
  // integrator restart, and a command equal to the current one costs nothing.
  void setFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);
  void setWristRate(double rate);
  void setPitchRate(robot::Side side, double rate);
  void setRollRate(robot::Side side, double rate);  // rate of the roller's gel surface
  void setFingerSetpoint(robot::Side side, double position);

  void advanceTo(double time);  // integrates with CPodes to exactly `time`

  [[nodiscard]] double time() const;
  // True joint coordinates as the Simbody mobilizers have them (roll: the gel shell's angle).
  [[nodiscard]] robot::JointVector joints() const;
  [[nodiscard]] Eigen::Isometry3d worldFromFlange() const;
  [[nodiscard]] Eigen::Isometry3d worldFromObject() const;
  // World <- roller sensor frame R of gripper_model.hpp, from the pitch body's pose.
  [[nodiscard]] Eigen::Isometry3d worldFromRoller(robot::Side side) const;
  [[nodiscard]] Eigen::Vector3d objectAngularVelocityInWorld() const;
  // Every roller contact sphere's contact with the object now (see RollerContact).
  [[nodiscard]] std::vector<RollerContact> rollerContacts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::sim
