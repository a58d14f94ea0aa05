// IDEALIZED sensing, the paper's own protocol (`--sim ideal`): the belief receives true
// surface points of each explored section and the object's pose in the hand is known
// exactly. It reads the simulator's Oracle, so only the application and evaluation code wire
// it in; the nodes see it as any other robot::ObjectSensing and cannot tell it apart from the
// tactile reconstruction.
//
// One revolution about the roller axis sweeps the band of the object within `half_width` of
// the plane through the contacts, perpendicular to that axis (default: half the sensor's axial
// length, 20 mm, the part of a roller that carries gel): every surface point of that band, as
// the paper's protocol reads. With `touchable_only`, only what a straight roller can reach: in
// each direction across the axis it touches the band's outermost point, and its gel lets it
// reach the surface within `contact_depth` of that (default: the gel's thickness, 3 mm), so end
// caps, hollows and the far side of a concavity stay unseen, as they do for the real rollers.
// Its object frame is the true one (origin at the volume centroid).
#pragma once

#include <cstdint>
#include <random>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/object_sensing.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/sim/oracle.hpp"

namespace tactex::sim {

struct IdealSensingOptions {
  double half_width = 0.02;       // m, band half-width about the contact plane
  int points_per_section = 150;   // true surface points per explored section
  double noise_sigma = 0.0;       // m, isotropic Gaussian noise added to each point
  bool touchable_only = false;    // keep only the band's points a roller can reach
  double contact_depth = 0.003;   // m, how far inside the support line the gel still touches
  int candidates_per_point = 20;  // band points drawn per kept point before the contact test
  std::uint64_t seed = 1;         // the sampling's generator

  static const robot::ParameterList<IdealSensingOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

class IdealObjectSensing final : public robot::ObjectSensing {
 public:
  // `oracle` must outlive the sensing. Throws robot::InvalidParameter for bad options.
  IdealObjectSensing(const Oracle& oracle, robot::GripperModel model,
                     IdealSensingOptions options = {});

  void observe(const robot::SensorFrame& frame) override;
  void setObjectPressed(bool /*pressed*/) override {}
  void beginSection() override;
  [[nodiscard]] robot::SensedSection endSection() override;
  [[nodiscard]] Eigen::Isometry3d objectInHand() const override;
  // The true volume centroid (the frame's origin): the paper's belief lived in the object
  // frame.
  [[nodiscard]] std::optional<Eigen::Vector3d> knownCentre() const override {
    return Eigen::Vector3d::Zero();
  }
  [[nodiscard]] std::string name() const override { return "ideal"; }

 private:
  // Adds the noise, appends the section's points to all points and says what was sensed.
  robot::SensedSection finishSection(robot::SensedSection section);

  const Oracle& oracle_;
  robot::GripperModel model_;
  IdealSensingOptions options_;
  std::mt19937_64 rng_;
  robot::JointVector joints_ = robot::JointVector::Zero();
  Eigen::Matrix3Xd all_points_;
  bool in_section_ = false;
};

}  // namespace tactex::sim
