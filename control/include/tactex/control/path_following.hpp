// Moving the hand along a planned approach path: one flange twist per control period toward
// the next waypoint (translation and rotation together, each capped at its speed), moving on
// when the waypoint is within tolerance. The wrist and rollers hold still, so the hand and the
// object in it move as one body with the flange.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "tactex/control/motion_status.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

struct PathFollowingOptions {
  double speed = 0.05;                        // m/s, largest hand speed
  double angular_speed = 0.5;                 // rad/s, largest hand rotation rate
  double gain = 4.0;                          // 1/s, proportional approach to a waypoint
  double position_tolerance = 0.5e-3;         // m, a waypoint is reached within this
  double angle_tolerance = 0.2 * M_PI / 180;  // rad
  double period = 0.01;                       // s per grasper step
  double max_seconds = 60.0;                  // s for the whole path

  static const robot::ParameterList<PathFollowingOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

struct PathFollowingReport {
  std::string reason;  // one line with the numbers
  int waypoints_reached = 0;
  double seconds = 0.0;               // s of grasper steps
  double final_position_error = 0.0;  // m to the last waypoint
};

class PathFollowing {
 public:
  // `waypoints`: world <- hand. Throws std::invalid_argument for an empty path or a
  // non-finite waypoint, robot::InvalidParameter for bad options. `grasper` must outlive it.
  void start(robot::RollerGrasper& grasper, std::vector<Eigen::Isometry3d> waypoints,
             const PathFollowingOptions& options = {});
  // One control period: at most one grasper step. Throws std::logic_error before start.
  MotionStatus tick();
  // Stops the hand at once; does nothing when not running.
  void halt();

  [[nodiscard]] MotionStatus status() const { return status_; }
  [[nodiscard]] const PathFollowingReport& report() const { return report_; }

 private:
  robot::RollerGrasper* grasper_ = nullptr;
  std::vector<Eigen::Isometry3d> waypoints_;
  PathFollowingOptions options_;
  std::size_t next_ = 0;
  MotionStatus status_ = MotionStatus::kIdle;
  PathFollowingReport report_;
};

}  // namespace tactex::control
