// Private to tactex::control: the rolling lever seen in the estimate's motion, for the ticks on
// which the tactile maps cannot measure it (a contact outside a sensor's window).
//
// Rolling at pitch p turns the object relative to the hand by theta = -(r / 2d) * ds about the
// roller axis a(p), ds the change of the roll-rate sum's angle. Each control period gives the
// estimate's turn about a(p) and the commanded u = -(r / 2) ds; the lever is the least-squares
// fit of theta = u / d over the recent periods, each weighted by exp(-age / time_constant).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace tactex::control::detail {

class LeverFromMotion {
 public:
  explicit LeverFromMotion(double time_constant);

  void reset();

  // One control period. Orientations are hand <- object before and after it (the estimate,
  // the wrist taken out); `pitch` the mean roller pitch; `roll_sum_change` (rad) the change of
  // roll_L + roll_R; `roller_radius` (m). Pitch drag turns the object about the grasp axis,
  // perpendicular to every roller axis, so it does not enter.
  void observe(const Eigen::Matrix3d& before, const Eigen::Matrix3d& after, double pitch,
               double roll_sum_change, double roller_radius, double period);

  // The fitted lever (m), once the recent periods have rolled enough to tell it; empty
  // before, or when the fit is not a positive finite length.
  [[nodiscard]] std::optional<double> lever() const;

 private:
  double time_constant_;
  double turn_times_command_ = 0.0;  // weighted sum of theta * u
  double command_squared_ = 0.0;     // weighted sum of u^2
  double weight_ = 0.0;              // weighted count of rolling periods
};

}  // namespace tactex::control::detail
