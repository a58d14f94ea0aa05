// Rigid motions as 6-vectors: the exponential and logarithm of SE(3) and its adjoint, shared by
// the odometry, the registration's information matrices and the pose graph. A twist is ordered
// (rotation, translation): xi = (omega, v), so that a point moves by omega x p + v.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tactex::geometry {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

[[nodiscard]] Eigen::Matrix3d skew(const Eigen::Vector3d& v);

// exp: twist -> rigid motion; log: its inverse for rotation angles below pi.
[[nodiscard]] Eigen::Isometry3d se3Exp(const Vector6d& twist);
[[nodiscard]] Vector6d se3Log(const Eigen::Isometry3d& motion);

// Ad_T with T exp(xi) T^-1 = exp(Ad_T xi).
[[nodiscard]] Matrix6d adjoint(const Eigen::Isometry3d& motion);

// The nearest rigid motion: the rotation re-orthonormalized through a unit quaternion, the
// translation kept. Chains that compose many steps and registrations use it at every link:
// Isometry3d::inverse() transposes the rotation, so a rotation off SO(3) by e returned from
// pose -> seed -> registration -> pose off by about 3e, and ~30 keyframes in the seeds of
// the reconstruction were sheared by percent and ICP failed.
[[nodiscard]] Eigen::Isometry3d nearestRigid(const Eigen::Isometry3d& motion);

// Rotation angle of a motion in [0, pi] (rad).
[[nodiscard]] double rotationAngle(const Eigen::Isometry3d& motion);

}  // namespace tactex::geometry
