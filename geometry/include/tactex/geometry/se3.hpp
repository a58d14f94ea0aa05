// Rigid motions as 6-vectors: the exponential and logarithm of SE(3) and its adjoint, shared by
// the odometry, the registration's information matrices and the pose graph. A twist is ordered
// (rotation, translation): xi = (omega, v), so that a point moves by omega x p + v.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tactex/geometry/so3.hpp"

namespace tactex::geometry {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// exp: twist -> rigid motion; log: its inverse, with the rotation part from logMap (angles in
// [0, pi]).
[[nodiscard]] Eigen::Isometry3d se3Exp(const Vector6d& twist);
[[nodiscard]] Vector6d se3Log(const Eigen::Isometry3d& motion);

// Ad_T with T exp(xi) T^-1 = exp(Ad_T xi).
[[nodiscard]] Matrix6d adjoint(const Eigen::Isometry3d& motion);

// The nearest rigid motion: the rotation re-orthonormalized through a unit quaternion, the
// translation kept. Isometry3d::inverse() transposes the rotation, so a chain of compositions
// and inverses amplifies any departure from SO(3); chains apply this at every link.
[[nodiscard]] Eigen::Isometry3d nearestRigid(const Eigen::Isometry3d& motion);

}  // namespace tactex::geometry
