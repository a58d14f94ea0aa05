// Point-to-plane ICP between tactile patches (PCL behind a pimpl), with what the pose graph
// needs from it: the registered motion, how well the patches fit, and an information matrix
// that is zero along directions the geometry does not constrain (a sphere turning about its
// centre, a cylinder about its axis), where the seed is kept instead.
//
// Failures are results (RegistrationResult's status and reason), never console output: the
// first PatchRegistration of a process turns PCL's own console messages off (unless
// PCL_VERBOSITY_LEVEL is set in the environment, PCL's switch for debugging it).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "tactex/geometry/se3.hpp"

namespace tactex::estimation {

struct RegistrationOptions {
  // Two passes: a wide capture range first, then a tight one. The tight pass matters: where
  // the patches do not overlap, source points pair with the target's rim, and on a curved
  // surface those pairs bias the rotation; a tight radius drops most of them.
  double capture_distance = 0.002;            // m, first pass
  double max_correspondence_distance = 6e-4;  // m, final pass and statistics
  int max_iterations = 20;
  // Every n-th source point enters ICP (the target keeps all), fewer when the source would
  // drop below min_points.
  int source_stride = 2;
  // Per cloud, after striding; low enough for small contacts (a few tens of pixels at 0.8 mm
  // gel indentation).
  int min_points = 15;
  // Approximate nearest neighbours (FLANN's eps: a match within (1 + eps) times the nearest
  // distance). Point-to-plane measures along the matched normal, so a slightly farther match on
  // the same smooth patch changes the residual little, and the search prunes far more.
  double search_epsilon = 0.5;
  double max_rms_residual = 3e-4;    // m, point-to-plane at the result; worse is rejected
  double min_inlier_fraction = 0.5;  // source points with a target within the distance
  // Directions whose curvature (eigenvalue of the point-to-plane Hessian, translation scaled
  // by the patch radius) is below this share of the largest are treated as unconstrained.
  double degeneracy_ratio = 2e-3;
  double max_correction_angle = 0.25;         // rad away from the seed; more is rejected
  double max_correction_translation = 0.004;  // m
  double residual_sigma = 3e-4;  // m per point, inflated for correlated errors; scales information
};

enum class RegistrationStatus {
  kConstrained,           // all six directions registered
  kPartiallyConstrained,  // some directions kept from the seed (degenerate geometry)
  kRejected,              // too few points, poor fit, or an implausible jump: seed kept
};

[[nodiscard]] const char* toString(RegistrationStatus status);

struct RegistrationResult {
  RegistrationStatus status = RegistrationStatus::kRejected;
  // Maps source coordinates into target coordinates; the seed when rejected.
  Eigen::Isometry3d target_from_source = Eigen::Isometry3d::Identity();
  // Information of a left perturbation target_from_source <- exp(eta) target_from_source,
  // eta a twist in target coordinates. Zero when rejected.
  geometry::Matrix6d information = geometry::Matrix6d::Zero();
  double rms_residual = 0.0;  // m, point-to-plane over inliers
  double inlier_fraction = 0.0;
  int constrained_directions = 0;
  const char* reason = "";  // why it was rejected, for logs
};

class PatchRegistration {
 public:
  explicit PatchRegistration(const RegistrationOptions& options = {});
  ~PatchRegistration();
  PatchRegistration(PatchRegistration&&) noexcept;
  PatchRegistration& operator=(PatchRegistration&&) noexcept;

  // The fixed cloud (unit normals). Builds its search tree once for any number of align()
  // calls. Throws std::invalid_argument on mismatched sizes or non-finite values.
  void setTarget(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                 const Eigen::Ref<const Eigen::Matrix3Xd>& normals);

  // Registers the source cloud onto the target starting from `seed` (target <- source).
  // Both clouds are recentred on the target's centroid first: PCL's linearized point-to-plane
  // step is accurate only for small lever arms. Throws std::logic_error without a target.
  [[nodiscard]] RegistrationResult align(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                                         const Eigen::Ref<const Eigen::Matrix3Xd>& normals,
                                         const Eigen::Isometry3d& seed);

  [[nodiscard]] const RegistrationOptions& options() const { return options_; }

 private:
  struct Impl;
  RegistrationOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::estimation
