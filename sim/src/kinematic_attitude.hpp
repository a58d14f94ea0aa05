// The object's orientation in the hand as a quaternion ODE, dq/dt = 1/2 (0, w(t)) * q with w in
// the hand frame, integrated by SUNDIALS CVODE (Adams-Moulton, fixed-point iteration: the
// system is small and not stiff). Private to the kinematic world.
#pragma once

#include <Eigen/Geometry>
#include <memory>

namespace tactex::sim::kinematic {

// Angular velocity (hand frame, rad/s) at `elapsed` seconds into the current step.
class AngularVelocityField {
 public:
  virtual ~AngularVelocityField() = default;
  [[nodiscard]] virtual Eigen::Vector3d at(double elapsed) const = 0;
};

class AttitudeIntegrator {
 public:
  AttitudeIntegrator(double relative_tolerance, double absolute_tolerance);
  ~AttitudeIntegrator();
  AttitudeIntegrator(const AttitudeIntegrator&) = delete;
  AttitudeIntegrator& operator=(const AttitudeIntegrator&) = delete;

  // Integrates over [0, duration] from `start` (hand <- object) and returns the orientation at
  // the end, renormalised. The field may change between calls (the solver restarts each call,
  // since commands change the right-hand side discontinuously at step boundaries).
  [[nodiscard]] Eigen::Quaterniond advance(const Eigen::Quaterniond& start, double duration,
                                           const AngularVelocityField& field);

  [[nodiscard]] long totalSteps() const { return total_steps_; }

 private:
  struct Solver;
  std::unique_ptr<Solver> solver_;
  long total_steps_ = 0;
};

}  // namespace tactex::sim::kinematic
