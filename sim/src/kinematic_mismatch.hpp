// The kinematic world's departures from the motion and sensing model the estimator assumes
// (slip that varies with the contact, a rolling-ratio error, an axial wobble, revolute encoder
// noise, contacts that drop out), configured by WorldConfig and all off by default. Private to
// the kinematic world.
//
// Its draws come from a generator of its own, seeded from WorldConfig::seed: switching one
// mismatch on then leaves every other draw of the world (slip noise, encoder and depth noise)
// as it was, so a run with it differs from one without by that mismatch alone.
#pragma once

#include <array>
#include <random>

#include "tactex/robot/joints.hpp"
#include "tactex/robot/sensor_frame.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::sim::kinematic {

class Mismatch {
 public:
  explicit Mismatch(const WorldConfig& config);

  // Per roller, the share of its roll that reaches the object relative to the mean share
  // 1 - slip.fraction, at the roller angles in `joints`: exactly 1 with slip.variation off.
  [[nodiscard]] std::array<double, 2> contactShares(const robot::JointVector& joints) const;
  // 1 + slip.rolling_ratio_error.
  [[nodiscard]] double rollingRatio() const { return rolling_ratio_; }

  [[nodiscard]] bool wobbles() const { return axial_wobble_ > 0.0; }
  // Adds the object's in-hand rotation angle of one step to the wobble's phase.
  void addTurn(double angle) { turned_ += angle; }
  // m along hand y where the object's centroid sits now: exactly 0 with axial_wobble off.
  [[nodiscard]] double axialOffset() const;

  // Revolute encoder noise on a reading's joints and contact dropout on its maps.
  void perturbJoints(robot::JointVector& joints);
  void perturbMap(robot::TactileMap& map);

 private:
  double slip_fraction_;
  double variation_;
  double rolling_ratio_;
  double revolute_sigma_;
  double axial_wobble_;
  double dropout_;
  std::mt19937_64 rng_;
  double stiffness_phase_ = 0.0;  // rad, roller angle where the gel is stiffest
  double wobble_phase_ = 0.0;     // rad
  double turned_ = 0.0;           // rad, the object's in-hand rotation accumulated step by step
};

}  // namespace tactex::sim::kinematic
