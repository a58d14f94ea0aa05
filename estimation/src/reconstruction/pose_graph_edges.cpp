#include "pose_graph_edges.hpp"

namespace tactex::estimation::detail {

PoseGraphEdge odometryEdge(int from, const Eigen::Isometry3d& from_pose,
                           const Eigen::Isometry3d& to_pose, const Eigen::Vector3d& pivot_in_hand,
                           const ReconstructorOptions& options) {
  PoseGraphEdge edge;
  edge.from = from;
  edge.to = from + 1;
  edge.measured = from_pose.inverse() * to_pose;
  edge.information = odometryInformation(edge.measured, to_pose.inverse() * pivot_in_hand, options);
  return edge;
}

geometry::Matrix6d odometryInformation(const Eigen::Isometry3d& step, const Eigen::Vector3d& pivot,
                                       const ReconstructorOptions& options) {
  const Eigen::AngleAxisd rotation(step.linear());
  const double along =
      options.odometry_relative_sigma * rotation.angle() + options.odometry_rotation_sigma;
  const Eigen::Vector3d axis =
      rotation.angle() > 1e-9 ? Eigen::Vector3d(rotation.axis()) : Eigen::Vector3d::UnitY();
  const double floor2 = options.odometry_rotation_sigma * options.odometry_rotation_sigma;
  const Eigen::Matrix3d rotation_covariance =
      floor2 * Eigen::Matrix3d::Identity() + (along * along - floor2) * axis * axis.transpose();
  // A rotation omega about the pivot is the twist (omega, pivot x omega).
  Eigen::Matrix<double, 6, 3> lever;
  lever.topRows<3>().setIdentity();
  lever.bottomRows<3>() = geometry::skew(pivot);
  geometry::Matrix6d covariance = lever * rotation_covariance * lever.transpose();
  covariance.bottomRightCorner<3, 3>() += options.odometry_translation_sigma *
                                          options.odometry_translation_sigma *
                                          Eigen::Matrix3d::Identity();
  return covariance.inverse();
}

PoseGraphEdge registrationEdge(int from, int to, const Eigen::Isometry3d& from_pose,
                               const RegistrationResult& result) {
  PoseGraphEdge edge;
  edge.from = from;
  edge.to = to;
  edge.measured = from_pose.inverse() * result.target_from_source.inverse() * from_pose;
  const geometry::Matrix6d ad = geometry::adjoint(from_pose);
  edge.information = ad.transpose() * result.information * ad;
  edge.information = 0.5 * (edge.information + edge.information.transpose());
  return edge;
}

geometry::Matrix6d revolutionInformation(const Eigen::Vector3d& pivot,
                                         const ReconstructorOptions& options) {
  Eigen::Matrix<double, 6, 3> lever;
  lever.topRows<3>().setIdentity();
  lever.bottomRows<3>() = geometry::skew(pivot);
  const double rotation2 = options.revolution_rotation_sigma * options.revolution_rotation_sigma;
  geometry::Matrix6d covariance = rotation2 * lever * lever.transpose();
  covariance.bottomRightCorner<3, 3>() += options.revolution_translation_sigma *
                                          options.revolution_translation_sigma *
                                          Eigen::Matrix3d::Identity();
  return covariance.inverse();
}

}  // namespace tactex::estimation::detail
