// IDEALIZED sensing, the paper's own protocol (`--sim ideal`): the belief receives true
// surface points of each explored section and the object's pose in the hand is known
// exactly. It reads the simulator's Oracle, so only the application and evaluation code wire
// it in; the nodes see it as any other robot::ObjectSensing and cannot tell it apart from the
// tactile reconstruction. Its object frame is the true one (origin at the volume centroid).
//
// How it reads the paper: there, an exploration step is one full rotation of the object along
// a chosen cross section, and the cross sections are the horizontal slices of uniform width
// that the scoring cuts the object into (its Fig. 3; here ScoringOptions::slab_width, 5 mm),
// one of which the acquisition picks (its Eq. 6). So one step senses one section: the band
// within `half_width` of the plane through the contacts, perpendicular to the roller axis
// (default 2.5 mm, a 5 mm section), and of that band only what the rollers can touch over the
// revolution (`touchable_only`, on by default): a straight roller pressing from a direction
// across the axis touches the band's outermost point in that direction, and its gel reaches
// the surface within `contact_depth` of that support line (default the gel's thickness,
// 3 mm). End caps, hollows and the far side of a concavity stay unseen, as they do for the
// real rollers.
//
// Why not the sensor's axial length (40 mm, the old default): on a curved object a roller
// touches a patch about 2 sqrt(2 rho d) long along its axis, 5-9 mm for the curvature radii
// rho = 4-12 mm of the generated objects' short half extents at the kinematic world's
// d = 0.8 mm of indentation: one to two sections, not eight; the rest of the gel touches
// nothing. A 40 mm band let one step sense most of the object (the measured shares are in
// docs/results/ideal_band_and_success.md), so missions ended at the first step, before any
// policy had acted.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/object_sensing.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/sim/oracle.hpp"

namespace tactex::sim {

struct IdealSensingOptions {
  double half_width = 0.0025;     // m, band half-width about the contact plane
  int points_per_section = 150;   // true surface points per explored section
  double noise_sigma = 0.0;       // m, isotropic Gaussian noise added to each point
  bool touchable_only = true;     // keep only the band's points a roller can reach
  double contact_depth = 0.003;   // m, how far inside the support line the gel still touches
  int candidates_per_point = 20;  // band points drawn per kept point before the contact test
  std::uint64_t seed = 1;         // the sampling's generator

  static const robot::ParameterList<IdealSensingOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

// What one ideal section senses: true surface points (object frame) of the band within
// options.half_width of the plane {p : axis . p = centre}, uniform by area over what is kept
// (with touchable_only, the part rollerReachable keeps), with options.noise_sigma of isotropic
// Gaussian noise; options.points_per_section of them, or fewer when the reachable part holds
// fewer of the candidates drawn; none when the band misses the object (a section chosen beyond
// the true object's ends). Throws std::invalid_argument when `axis` is not a unit vector or
// `centre` is not finite, robot::InvalidParameter for options out of range. Paper-mode
// missions sense through it too.
[[nodiscard]] Eigen::Matrix3Xd idealSectionPoints(const Oracle& oracle, const Eigen::Vector3d& axis,
                                                  double centre, const IdealSensingOptions& options,
                                                  std::mt19937_64& rng);

// The columns of `band` (points of one band about `axis`, unit) within `depth` of the band's
// support line in some direction across the axis: where a straight roller pressing from that
// direction touches, its gel `depth` deep. 360 directions, so a support line is found to
// within r (1 - cos 0.5 deg), 1 micrometre at 30 mm.
[[nodiscard]] Eigen::Matrix3Xd rollerReachable(const Eigen::Matrix3Xd& band,
                                               const Eigen::Vector3d& axis, double depth);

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
  const Oracle& oracle_;
  robot::GripperModel model_;
  IdealSensingOptions options_;
  std::mt19937_64 rng_;
  robot::JointVector joints_ = robot::JointVector::Zero();
  Eigen::Matrix3Xd all_points_;
  bool in_section_ = false;
};

}  // namespace tactex::sim
